// The lane kernels of pack_kernel.hpp, written once over Pack<W>. Included by
// pack_kernel_<isa>.cpp with SIXDOF_LANE_ISA set to that file's namespace
// (isa_sse2, isa_avx2, isa_avx512) and compiled for that instruction set.
// Formulas: the scalar sources named at each step; see pack_kernel.hpp for
// where this form differs from them (rounding only).
#ifndef SIXDOF_LANE_ISA
#error "pack_kernel_impl.hpp is included by the pack_kernel_<isa>.cpp translation units only"
#endif
// GCC 12's avx512fintrin.h initialises its "undefined" vectors from
// themselves (_mm512_undefined_pd), which -Wuninitialized reports at every use.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <immintrin.h>

#include <cmath>

#include "core/lanes/pack_kernel.hpp"

// glibc libmvec (x86_64 vector ABI names: b = SSE, d = AVX2, e = AVX-512).
extern "C" {
__m128d _ZGVbN2vv_pow(__m128d, __m128d);
__m128d _ZGVbN2v_exp(__m128d);
#if defined(__AVX2__)
__m256d _ZGVdN4vv_pow(__m256d, __m256d);
__m256d _ZGVdN4v_exp(__m256d);
#endif
#if defined(__AVX512F__)
__m512d _ZGVeN8vv_pow(__m512d, __m512d);
__m512d _ZGVeN8v_exp(__m512d);
#endif
}

namespace sixdof::lanes::SIXDOF_LANE_ISA {
namespace {

#include "core/lanes/pack_math.hpp"

template <int W>
struct V3 {
  Pack<W> x, y, z;
};

template <int W>
V3<W> load3(const double* x, int k) {
  return {Pack<W>::load(x + k * W), Pack<W>::load(x + (k + 1) * W), Pack<W>::load(x + (k + 2) * W)};
}
template <int W>
void store3(const V3<W>& v, double (*dst)[kMaxLanes]) {
  v.x.store(dst[0]);
  v.y.store(dst[1]);
  v.z.store(dst[2]);
}
template <int W>
V3<W> load3(const double (*src)[kMaxLanes]) {
  return {Pack<W>::load(src[0]), Pack<W>::load(src[1]), Pack<W>::load(src[2])};
}
// Row-major 3x3 of packs.
template <int W>
struct M3 {
  Pack<W> m[9];
  V3<W> operator*(const V3<W>& v) const {
    return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
            m[6] * v.x + m[7] * v.y + m[8] * v.z};
  }
  V3<W> transposed_times(const V3<W>& v) const {
    return {m[0] * v.x + m[3] * v.y + m[6] * v.z, m[1] * v.x + m[4] * v.y + m[7] * v.z,
            m[2] * v.x + m[5] * v.y + m[8] * v.z};
  }
};
template <int W>
M3<W> load9(const double (*src)[kMaxLanes]) {
  M3<W> r;
  for (int i = 0; i < 9; ++i) r.m[i] = Pack<W>::load(src[i]);
  return r;
}
template <int W>
void store9(const M3<W>& r, double (*dst)[kMaxLanes]) {
  for (int i = 0; i < 9; ++i) r.m[i].store(dst[i]);
}
template <int W>
V3<W> cross(const V3<W>& a, const V3<W>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// US 1976 hydrostatic layers, -5 km <= z <= 86 km (us1976::lower_equations):
// density and speed of sound.
template <int W>
void atmosphere_equations(const PackEnvironment& e, Pack<W> z_m, PackScratch& s) {
  const Pack<W> H = e.R0_m * z_m / (e.R0_m + z_m);  // eq. 18
  double Hb[W], L[W], Tb[W], pb[W], n[W];
  bool isothermal = false, gradient = false;
  for (int l = 0; l < W; ++l) {
    int i = 6;
    while (i > 0 && H[l] < e.layer_H_m[i]) --i;
    Hb[l] = e.layer_H_m[i];
    L[l] = e.layer_L_K_m[i];
    Tb[l] = e.layer_T_K[i];
    pb[l] = e.layer_p_Pa[i];
    n[l] = e.layer_exponent[i];
    (L[l] == 0.0 ? isothermal : gradient) = true;
  }
  const Pack<W> Lp = Pack<W>::load(L), Tbp = Pack<W>::load(Tb), pbp = Pack<W>::load(pb);
  const Pack<W> dH = H - Pack<W>::load(Hb);
  const Pack<W> T = Tbp + Lp * dH;  // eq. 23
  const Pack<W> zero = Pack<W>::splat(0.0), one = Pack<W>::splat(1.0);
  const Mask<W> has_gradient = Lp != zero;
  Pack<W> p = zero;
  if (gradient) {  // eq. 33a; lanes of isothermal layers take pow(1, 1)
    const Pack<W> base = select(has_gradient, Tbp / (Tbp + Lp * dH), one);
    const Pack<W> exponent = select(has_gradient, Pack<W>::load(n), one);
    p = pbp * pow(base, exponent);
  }
  if (isothermal) p = select(has_gradient, p, pbp * exp(-e.gmr_K_m * dH / Tbp));  // eq. 33b
  const Pack<W> rho = p * e.M0_kg_kmol / (e.Rstar_J_kmolK * T);          // eq. 42
  const Pack<W> a = sqrt(e.gamma * e.Rstar_J_kmolK * T / e.M0_kg_kmol);  // eq. 50
  rho.store(s.density_kg_m3);
  a.store(s.speed_of_sound_m_s);
}

// observe_environment (core/scenario/simulation.cpp) after the atmosphere.
template <int W>
void air_data(const PackEnvironment& e, const double* x, PackScratch& s) {
  V3<W> v_air_N = load3<W>(s.v_EB_N);
  const Pack<W> h = Pack<W>::load(s.h_m);
  if (e.wind == PackWind::Steady) {
    v_air_N.x = v_air_N.x - e.wind_N_m_s[0];
    v_air_N.y = v_air_N.y - e.wind_N_m_s[1];
    v_air_N.z = v_air_N.z - e.wind_N_m_s[2];
  } else if (e.wind == PackWind::LinearShear) {
    v_air_N.y = v_air_N.y - (e.wind_east_at_msl_m_s + e.wind_east_per_m_1_s * h);
  }
  const M3<W> R_BN = load9<W>(s.R_BN);
  const V3<W> v_air_B = R_BN * v_air_N;
  const Pack<W> tas = sqrt(v_air_B.x * v_air_B.x + v_air_B.y * v_air_B.y + v_air_B.z * v_air_B.z);
  const Pack<W> rho = Pack<W>::load(s.density_kg_m3);
  store3(v_air_B, s.v_air_B);
  tas.store(s.tas_m_s);
  (tas / Pack<W>::load(s.speed_of_sound_m_s)).store(s.mach);
  (0.5 * rho * tas * tas).store(s.qbar_Pa);
  // The air mass turns with the Earth: w_air = w_IB_B - R_BI omega_IE (omega along z).
  const V3<W> w = load3<W>(x, 10);
  (w.x - e.omega_rad_s * Pack<W>::load(s.R_BI[2])).store(s.w_air_B[0]);
  (w.y - e.omega_rad_s * Pack<W>::load(s.R_BI[5])).store(s.w_air_B[1]);
  (w.z - e.omega_rad_s * Pack<W>::load(s.R_BI[8])).store(s.w_air_B[2]);
}

// observe_environment up to the atmosphere, and gravitation.
template <int W>
void environment(const PackEnvironment& e, double cos_wt, double sin_wt, const double* x, PackScratch& s) {
  const double c = cos_wt, sn = sin_wt;
  const V3<W> r_I = load3<W>(x, 0), v_I = load3<W>(x, 3);
  // R_EI = rotation_z_passive(omega t) = [c s 0; -s c 0; 0 0 1].
  const V3<W> r_E{c * r_I.x + sn * r_I.y, c * r_I.y - sn * r_I.x, r_I.z};
  // v relative to the Earth, in I: v - omega_IE x r, then in E.
  const V3<W> vr_I{v_I.x + e.omega_rad_s * r_I.y, v_I.y - e.omega_rad_s * r_I.x, v_I.z};
  const V3<W> vr_E{c * vr_I.x + sn * vr_I.y, c * vr_I.y - sn * vr_I.x, vr_I.z};

  // Geodetic latitude (geodetic_from_ecef, core/earth/ellipsoid.cpp): Bowring
  // on the parametric latitude u, every angle as a normalised (cos, sin) pair.
  const Pack<W> zero = Pack<W>::splat(0.0), one = Pack<W>::splat(1.0);
  const Pack<W> p = sqrt(r_E.x * r_E.x + r_E.y * r_E.y);
  auto normalise = [](Pack<W>& c_out, Pack<W>& s_out, Pack<W> cx, Pack<W> sy) {
    const Pack<W> inv = 1.0 / sqrt(cx * cx + sy * sy);
    c_out = cx * inv;
    s_out = sy * inv;
  };
  Pack<W> cu, su, cl, sl;
  normalise(cu, su, e.b_m * p, e.a_m * r_E.z);
  for (int pass = 0; pass < 3; ++pass) {
    normalise(cl, sl, p - e.e2 * e.a_m * (cu * cu * cu), r_E.z + e.ep2 * e.b_m * (su * su * su));
    normalise(cu, su, cl, (1.0 - e.f) * sl);
  }
  const Pack<W> h = p * cl + r_E.z * sl - e.a_m * sqrt(1.0 - e.e2 * sl * sl);
  h.store(s.h_m);
  // Longitude as (cos, sin) = (x, y)/p; on the axis atan2(0, 0) = 0.
  const Mask<W> off_axis = p > zero;
  const Pack<W> co = select(off_axis, r_E.x / p, one), so = select(off_axis, r_E.y / p, zero);
  // R_NE (dcm_ned_from_ecef) and v_EB_N.
  M3<W> R_NE;
  R_NE.m[0] = -sl * co, R_NE.m[1] = -sl * so, R_NE.m[2] = cl;
  R_NE.m[3] = -so, R_NE.m[4] = co, R_NE.m[5] = zero;
  R_NE.m[6] = -cl * co, R_NE.m[7] = -cl * so, R_NE.m[8] = -sl;
  store3(R_NE * vr_E, s.v_EB_N);

  // Attitude: R_BI from the normalised quaternion (Eigen's toRotationMatrix gives R_IB).
  Pack<W> qw = Pack<W>::load(x + 6 * W), qx = Pack<W>::load(x + 7 * W), qy = Pack<W>::load(x + 8 * W),
          qz = Pack<W>::load(x + 9 * W);
  const Pack<W> qn2 = qw * qw + qx * qx + qy * qy + qz * qz;
  const Pack<W> qn = select(qn2 > zero, sqrt(qn2), one);
  qw = qw / qn, qx = qx / qn, qy = qy / qn, qz = qz / qn;
  M3<W> R_BI;  // transpose of R_IB
  R_BI.m[0] = 1.0 - 2.0 * (qy * qy + qz * qz);
  R_BI.m[1] = 2.0 * (qx * qy + qz * qw);
  R_BI.m[2] = 2.0 * (qx * qz - qy * qw);
  R_BI.m[3] = 2.0 * (qx * qy - qz * qw);
  R_BI.m[4] = 1.0 - 2.0 * (qx * qx + qz * qz);
  R_BI.m[5] = 2.0 * (qy * qz + qx * qw);
  R_BI.m[6] = 2.0 * (qx * qz + qy * qw);
  R_BI.m[7] = 2.0 * (qy * qz - qx * qw);
  R_BI.m[8] = 1.0 - 2.0 * (qx * qx + qy * qy);
  store9(R_BI, s.R_BI);
  // R_BN = R_BI R_IN, R_IN = (R_NE R_EI)^T.
  M3<W> R_NI;
  for (int i = 0; i < 3; ++i) {
    R_NI.m[3 * i + 0] = c * R_NE.m[3 * i + 0] - sn * R_NE.m[3 * i + 1];
    R_NI.m[3 * i + 1] = sn * R_NE.m[3 * i + 0] + c * R_NE.m[3 * i + 1];
    R_NI.m[3 * i + 2] = R_NE.m[3 * i + 2];
  }
  M3<W> R_BN;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      R_BN.m[3 * i + j] = R_BI.m[3 * i] * R_NI.m[3 * j] + R_BI.m[3 * i + 1] * R_NI.m[3 * j + 1] +
                          R_BI.m[3 * i + 2] * R_NI.m[3 * j + 2];
  store9(R_BN, s.R_BN);

  // Gravitation in E (j2_acceleration / inverse_square_acceleration), then in I.
  const Pack<W> r2 = r_E.x * r_E.x + r_E.y * r_E.y + r_E.z * r_E.z;
  const Pack<W> rn = sqrt(r2);
  const Pack<W> mu_r3 = e.mu_m3_s2 / (r2 * rn);
  V3<W> g_E;
  if (e.j2) {
    const Pack<W> z2_r2 = r_E.z * r_E.z / r2;
    const Pack<W> k = 1.5 * e.j2_coefficient * e.r_ref_m * e.r_ref_m / r2;
    const Pack<W> kxy = 1.0 + k * (1.0 - 5.0 * z2_r2);
    g_E = {-mu_r3 * r_E.x * kxy, -mu_r3 * r_E.y * kxy, -mu_r3 * r_E.z * (1.0 + k * (3.0 - 5.0 * z2_r2))};
  } else {
    g_E = {-mu_r3 * r_E.x, -mu_r3 * r_E.y, -mu_r3 * r_E.z};
  }
  if (e.geocentric_radial) {
    const Pack<W> g_over_r = sqrt(g_E.x * g_E.x + g_E.y * g_E.y + g_E.z * g_E.z) / rn;
    g_E = {-g_over_r * r_E.x, -g_over_r * r_E.y, -g_over_r * r_E.z};
  }
  // R_IE = R_EI^T.
  store3(V3<W>{c * g_E.x - sn * g_E.y, sn * g_E.x + c * g_E.y, g_E.z}, s.g_I);

  // Lanes outside -5..86 km get values here that the driver replaces.
  if (e.atmosphere_equations) atmosphere_equations<W>(e, h, s);
}

// CoefficientAero::loads_from_outputs, AtmosphericFlight::complete, rigid_body_derivative.
template <int W>
void derivative(const PackVehicles& veh, const PackScratch& s, const double* x, double* dxdt) {
  const Pack<W> zero = Pack<W>::splat(0.0), one = Pack<W>::splat(1.0);
  const V3<W> v_air_B = load3<W>(s.v_air_B);
  const Pack<W> tas = Pack<W>::load(s.tas_m_s), qbar = Pack<W>::load(s.qbar_Pa);
  const Mask<W> loaded = qbar > zero && tas > zero;  // no air-relative motion, no load
  const Pack<W> qs = select(loaded, qbar * Pack<W>::load(s.sref_m2), zero);
  const Pack<W> inv_tas = select(loaded, 1.0 / tas, zero);
  // sin, cos of alpha = atan2(w, u) from the ratios; atan2(0, +-0) = 0 or pi.
  const Pack<W> uw = sqrt(v_air_B.x * v_air_B.x + v_air_B.z * v_air_B.z);
  const Mask<W> has_uw = uw > zero;
  const Pack<W> sa = select(has_uw, v_air_B.z / uw, zero);
  const Pack<W> ca = select(has_uw, v_air_B.x / uw, select(v_air_B.x < zero, -one, one));
  const Pack<W> cd = Pack<W>::load(s.cd), cl = Pack<W>::load(s.cl), cy = Pack<W>::load(s.cy);
  const V3<W> F{qs * (-cd * (v_air_B.x * inv_tas) + cl * sa), qs * (-cd * (v_air_B.y * inv_tas) + cy),
                qs * (-cd * (v_air_B.z * inv_tas) - cl * ca)};
  const Pack<W> b = Pack<W>::load(s.bspan_m);
  const V3<W> M_mrc{qs * (Pack<W>::load(s.croll) * b), qs * (Pack<W>::load(s.cpitch) * Pack<W>::load(s.cbar_m)),
                    qs * (Pack<W>::load(s.cyaw) * b)};
  // M_cm = M_mrc - r_(mrc->cm) x F; a = g + R_IB F / m.
  const V3<W> rxF = cross(load3<W>(veh.r_MrcToCm_B_m), F);
  const V3<W> M{M_mrc.x - rxF.x, M_mrc.y - rxF.y, M_mrc.z - rxF.z};
  const Pack<W> m = Pack<W>::load(veh.mass_kg);
  const V3<W> F_I = load9<W>(s.R_BI).transposed_times(F);
  const V3<W> g = load3<W>(s.g_I);

  for (int k = 0; k < 3; ++k) Pack<W>::load(x + (3 + k) * W).store(dxdt + k * W);
  (g.x + F_I.x / m).store(dxdt + 3 * W);
  (g.y + F_I.y / m).store(dxdt + 4 * W);
  (g.z + F_I.z / m).store(dxdt + 5 * W);
  const Pack<W> qw = Pack<W>::load(x + 6 * W), qx = Pack<W>::load(x + 7 * W), qy = Pack<W>::load(x + 8 * W),
                qz = Pack<W>::load(x + 9 * W);
  const V3<W> w = load3<W>(x, 10);
  (0.5 * (-qx * w.x - qy * w.y - qz * w.z)).store(dxdt + 6 * W);
  (0.5 * (qw * w.x + qy * w.z - qz * w.y)).store(dxdt + 7 * W);
  (0.5 * (qw * w.y + qz * w.x - qx * w.z)).store(dxdt + 8 * W);
  (0.5 * (qw * w.z + qx * w.y - qy * w.x)).store(dxdt + 9 * W);
  // J w' = M - w x (J w)
  const V3<W> Jw = load9<W>(veh.J_B) * w;
  const V3<W> wxJw = cross(w, Jw);
  const V3<W> dw = load9<W>(veh.J_inv_B) * V3<W>{M.x - wxJw.x, M.y - wxJw.y, M.z - wxJw.z};
  dw.x.store(dxdt + 10 * W);
  dw.y.store(dxdt + 11 * W);
  dw.z.store(dxdt + 12 * W);
}

template <int W>
void normalize_attitude(double* x) {
  Pack<W> q[4];
  for (int i = 0; i < 4; ++i) q[i] = Pack<W>::load(x + (6 + i) * W);
  const Pack<W> n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  const Pack<W> n = select(n2 > Pack<W>::splat(0.0), sqrt(n2), Pack<W>::splat(1.0));
  for (int i = 0; i < 4; ++i) (q[i] / n).store(x + (6 + i) * W);
}

}  // namespace

template <int W>
KernelFunctions make_kernels() {
  return {&environment<W>, &air_data<W>, &derivative<W>, &normalize_attitude<W>};
}
template KernelFunctions make_kernels<2>();
template KernelFunctions make_kernels<4>();
template KernelFunctions make_kernels<8>();

}  // namespace sixdof::lanes::SIXDOF_LANE_ISA

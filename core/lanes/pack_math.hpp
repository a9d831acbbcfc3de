// W doubles as one value for the lane kernels (pack_kernel_impl.hpp): GCC/clang
// vector extensions, so + - * / and comparisons compile to the widest vector
// instructions of the translation unit's target (SSE2, AVX2 or AVX-512; see
// pack_kernel.hpp for the dispatch). sqrt is the correctly rounded vector
// instruction; pow and exp are glibc's libmvec (<= 1 ulp, documented by glibc,
// measured in tests/lanes/), called at the widest width the target has.
//
// Included only inside namespace sixdof::lanes::SIXDOF_LANE_ISA, so every
// instantiation belongs to one ISA: nothing compiled for AVX-512 can be
// merged by the linker into code that runs on a CPU without it.
#ifndef SIXDOF_LANE_ISA
#error "pack_math.hpp is included by the pack_kernel_<isa>.cpp translation units only"
#endif
// (no #pragma once: each kernel translation unit includes it once, in its own namespace)

// The vector types per width (GCC ignores a vector_size that depends on a
// template parameter, so each width is spelled out).
template <int W>
struct VectorTypes;
template <>
struct VectorTypes<2> {
  typedef double V __attribute__((vector_size(16)));
  typedef long long M __attribute__((vector_size(16)));
};
template <>
struct VectorTypes<4> {
  typedef double V __attribute__((vector_size(32)));
  typedef long long M __attribute__((vector_size(32)));
};
template <>
struct VectorTypes<8> {
  typedef double V __attribute__((vector_size(64)));
  typedef long long M __attribute__((vector_size(64)));
};

template <int W>
struct Pack {
  using V = typename VectorTypes<W>::V;
  using M = typename VectorTypes<W>::M;
  V v;

  static Pack load(const double* p) {
    Pack r;
    __builtin_memcpy(&r.v, p, sizeof r.v);
    return r;
  }
  static Pack splat(double s) {
    Pack r;
    r.v = V{} + s;
    return r;
  }
  void store(double* p) const { __builtin_memcpy(p, &v, sizeof v); }
  double operator[](int i) const { return v[i]; }
};

template <int W>
inline Pack<W> operator+(Pack<W> a, Pack<W> b) { return {a.v + b.v}; }
template <int W>
inline Pack<W> operator-(Pack<W> a, Pack<W> b) { return {a.v - b.v}; }
template <int W>
inline Pack<W> operator*(Pack<W> a, Pack<W> b) { return {a.v * b.v}; }
template <int W>
inline Pack<W> operator/(Pack<W> a, Pack<W> b) { return {a.v / b.v}; }
template <int W>
inline Pack<W> operator-(Pack<W> a) { return {-a.v}; }
template <int W>
inline Pack<W> operator+(Pack<W> a, double s) { return {a.v + s}; }
template <int W>
inline Pack<W> operator+(double s, Pack<W> a) { return {s + a.v}; }
template <int W>
inline Pack<W> operator-(Pack<W> a, double s) { return {a.v - s}; }
template <int W>
inline Pack<W> operator-(double s, Pack<W> a) { return {s - a.v}; }
template <int W>
inline Pack<W> operator*(Pack<W> a, double s) { return {a.v * s}; }
template <int W>
inline Pack<W> operator*(double s, Pack<W> a) { return {s * a.v}; }
template <int W>
inline Pack<W> operator/(Pack<W> a, double s) { return {a.v / s}; }
template <int W>
inline Pack<W> operator/(double s, Pack<W> a) { return {s / a.v}; }

template <int W>
struct Mask {
  typename Pack<W>::M m;
};
template <int W>
inline Mask<W> operator<(Pack<W> a, Pack<W> b) { return {a.v < b.v}; }
template <int W>
inline Mask<W> operator>(Pack<W> a, Pack<W> b) { return {a.v > b.v}; }
template <int W>
inline Mask<W> operator>=(Pack<W> a, Pack<W> b) { return {a.v >= b.v}; }
template <int W>
inline Mask<W> operator<=(Pack<W> a, Pack<W> b) { return {a.v <= b.v}; }
template <int W>
inline Mask<W> operator!=(Pack<W> a, Pack<W> b) { return {a.v != b.v}; }
template <int W>
inline Mask<W> operator||(Mask<W> a, Mask<W> b) { return {a.m | b.m}; }
template <int W>
inline Mask<W> operator&&(Mask<W> a, Mask<W> b) { return {a.m & b.m}; }

// m ? a : b lane by lane.
template <int W>
inline Pack<W> select(Mask<W> m, Pack<W> a, Pack<W> b) { return {m.m ? a.v : b.v}; }
template <int W>
inline bool all(Mask<W> m) {
  for (int i = 0; i < W; ++i)
    if (!m.m[i]) return false;
  return true;
}
template <int W>
inline bool any(Mask<W> m) {
  for (int i = 0; i < W; ++i)
    if (m.m[i]) return true;
  return false;
}

// Applies f8 / f4 / f2 (native vector functions of 8, 4, 2 doubles) to a over
// chunks of the widest native width the target has that divides W.
template <int W, class F8, class F4, class F2>
inline Pack<W> native_chunks(Pack<W> a, Pack<W> b, F8 f8, F4 f4, F2 f2) {
  Pack<W> r;
#if defined(__AVX512F__)
  if constexpr (W % 8 == 0) {
    for (int i = 0; i < W; i += 8) {
      __m512d x, y;
      __builtin_memcpy(&x, reinterpret_cast<const double*>(&a.v) + i, sizeof x);
      __builtin_memcpy(&y, reinterpret_cast<const double*>(&b.v) + i, sizeof y);
      const __m512d z = f8(x, y);
      __builtin_memcpy(reinterpret_cast<double*>(&r.v) + i, &z, sizeof z);
    }
    return r;
  }
#endif
#if defined(__AVX2__)
  if constexpr (W % 4 == 0) {
    for (int i = 0; i < W; i += 4) {
      __m256d x, y;
      __builtin_memcpy(&x, reinterpret_cast<const double*>(&a.v) + i, sizeof x);
      __builtin_memcpy(&y, reinterpret_cast<const double*>(&b.v) + i, sizeof y);
      const __m256d z = f4(x, y);
      __builtin_memcpy(reinterpret_cast<double*>(&r.v) + i, &z, sizeof z);
    }
    return r;
  }
#endif
  for (int i = 0; i < W; i += 2) {
    __m128d x, y;
    __builtin_memcpy(&x, reinterpret_cast<const double*>(&a.v) + i, sizeof x);
    __builtin_memcpy(&y, reinterpret_cast<const double*>(&b.v) + i, sizeof y);
    const __m128d z = f2(x, y);
    __builtin_memcpy(reinterpret_cast<double*>(&r.v) + i, &z, sizeof z);
  }
  (void)f8;
  (void)f4;
  return r;
}

template <int W>
inline Pack<W> sqrt(Pack<W> a) {
  return native_chunks(
      a, a,
#if defined(__AVX512F__)
      [](__m512d x, __m512d) { return _mm512_sqrt_pd(x); },
#else
      [](auto x, auto) { return x; },
#endif
#if defined(__AVX2__)
      [](__m256d x, __m256d) { return _mm256_sqrt_pd(x); },
#else
      [](auto x, auto) { return x; },
#endif
      [](__m128d x, __m128d) { return _mm_sqrt_pd(x); });
}

template <int W>
inline Pack<W> pow(Pack<W> a, Pack<W> b) {
  return native_chunks(
      a, b,
#if defined(__AVX512F__)
      [](__m512d x, __m512d y) { return _ZGVeN8vv_pow(x, y); },
#else
      [](auto x, auto) { return x; },
#endif
#if defined(__AVX2__)
      [](__m256d x, __m256d y) { return _ZGVdN4vv_pow(x, y); },
#else
      [](auto x, auto) { return x; },
#endif
      [](__m128d x, __m128d y) { return _ZGVbN2vv_pow(x, y); });
}

template <int W>
inline Pack<W> exp(Pack<W> a) {
  return native_chunks(
      a, a,
#if defined(__AVX512F__)
      [](__m512d x, __m512d) { return _ZGVeN8v_exp(x); },
#else
      [](auto x, auto) { return x; },
#endif
#if defined(__AVX2__)
      [](__m256d x, __m256d) { return _ZGVdN4v_exp(x); },
#else
      [](auto x, auto) { return x; },
#endif
      [](__m128d x, __m128d) { return _ZGVbN2v_exp(x); });
}

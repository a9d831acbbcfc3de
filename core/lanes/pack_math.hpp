// W doubles as one value for the lane kernels (pack_kernel_impl.hpp): GCC/clang
// vector extensions, so + - * / and comparisons compile to the widest vector
// instructions of the translation unit's target (SSE2, AVX2 or AVX-512; see
// pack_kernel.hpp for the dispatch). sqrt is the correctly rounded vector
// instruction; pow and exp are glibc's libmvec (<= 1 ulp by glibc's
// documentation; tests/lanes/ bounds their effect on the derivative), called
// at the widest width the target has, padded (native_chunks).
//
// Included only inside namespace sixdof::lanes::SIXDOF_LANE_ISA, so every
// instantiation belongs to one ISA: nothing compiled for AVX-512 can be
// merged by the linker into code that runs on a CPU without it
// (LaneKernelObjects.ExportOnlyTheirIsaNamespace checks the objects).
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
inline Mask<W> operator!=(Pack<W> a, Pack<W> b) { return {a.v != b.v}; }
template <int W>
inline Mask<W> operator&&(Mask<W> a, Mask<W> b) { return {a.m & b.m}; }

// m ? a : b lane by lane.
template <int W>
inline Pack<W> select(Mask<W> m, Pack<W> a, Pack<W> b) { return {m.m ? a.v : b.v}; }
// The widest native vector of the target, in doubles.
#if defined(__AVX512F__)
inline constexpr int kNativeWidth = 8;
#elif defined(__AVX2__)
inline constexpr int kNativeWidth = 4;
#else
inline constexpr int kNativeWidth = 2;
#endif

// Applies f(x, y), a native vector function of kNativeWidth doubles (one of
// f8 / f4 / f2, the one of this target), to a and b in chunks of that width.
// A narrower pack is padded with pad_value: a lane's result is then the same
// whatever the pack's width, so a variant gets the same bits in a pack of 8
// as alone (batch/lane_packs.hpp relies on it).
template <int W, class F8, class F4, class F2>
inline Pack<W> native_chunks(Pack<W> a, Pack<W> b, double pad_value, F8 f8, F4 f4, F2 f2) {
  constexpr int N = kNativeWidth;
  constexpr int padded = W < N ? N : W;
  double x[padded], y[padded], z[padded];
  for (int i = 0; i < padded; ++i) x[i] = y[i] = pad_value;
  a.store(x);
  b.store(y);
  for (int i = 0; i < padded; i += N) {
#if defined(__AVX512F__)
    const __m512d r = f8(_mm512_loadu_pd(x + i), _mm512_loadu_pd(y + i));
    _mm512_storeu_pd(z + i, r);
    (void)f4;
    (void)f2;
#elif defined(__AVX2__)
    const __m256d r = f4(_mm256_loadu_pd(x + i), _mm256_loadu_pd(y + i));
    _mm256_storeu_pd(z + i, r);
    (void)f8;
    (void)f2;
#else
    const __m128d r = f2(_mm_loadu_pd(x + i), _mm_loadu_pd(y + i));
    _mm_storeu_pd(z + i, r);
    (void)f8;
    (void)f4;
#endif
  }
  return Pack<W>::load(z);
}

#if defined(__AVX512F__)
#define SIXDOF_NATIVE_2(f8) [](__m512d x, __m512d y) { return f8(x, y); }
#define SIXDOF_NATIVE_1(f8) [](__m512d x, __m512d) { return f8(x); }
#else
#define SIXDOF_NATIVE_2(f8) [](auto x, auto) { return x; }
#define SIXDOF_NATIVE_1(f8) [](auto x, auto) { return x; }
#endif
#if defined(__AVX2__)
#define SIXDOF_NATIVE4_2(f4) [](__m256d x, __m256d y) { return f4(x, y); }
#define SIXDOF_NATIVE4_1(f4) [](__m256d x, __m256d) { return f4(x); }
#else
#define SIXDOF_NATIVE4_2(f4) [](auto x, auto) { return x; }
#define SIXDOF_NATIVE4_1(f4) [](auto x, auto) { return x; }
#endif

// The correctly rounded square root (the same bits at every width and ISA).
template <int W>
inline Pack<W> sqrt(Pack<W> a) {
  return native_chunks(a, a, 1.0, SIXDOF_NATIVE_1(_mm512_sqrt_pd), SIXDOF_NATIVE4_1(_mm256_sqrt_pd),
                       [](__m128d x, __m128d) { return _mm_sqrt_pd(x); });
}

// glibc libmvec, <= 1 ulp (glibc's documented bound for these variants).
template <int W>
inline Pack<W> pow(Pack<W> a, Pack<W> b) {
  return native_chunks(a, b, 1.0, SIXDOF_NATIVE_2(_ZGVeN8vv_pow), SIXDOF_NATIVE4_2(_ZGVdN4vv_pow),
                       [](__m128d x, __m128d y) { return _ZGVbN2vv_pow(x, y); });
}

template <int W>
inline Pack<W> exp(Pack<W> a) {
  return native_chunks(a, a, 0.0, SIXDOF_NATIVE_1(_ZGVeN8v_exp), SIXDOF_NATIVE4_1(_ZGVdN4v_exp),
                       [](__m128d x, __m128d) { return _ZGVbN2v_exp(x); });
}
#undef SIXDOF_NATIVE_1
#undef SIXDOF_NATIVE_2
#undef SIXDOF_NATIVE4_1
#undef SIXDOF_NATIVE4_2

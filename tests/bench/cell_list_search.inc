// The search loops of the cell-list baseline (cell_list.cpp includes this file twice: with
// CELL_LIST_AVX2 = 0 for the baseline instruction set and with CELL_LIST_AVX2 = 1 under an AVX2
// target pragma, each time in its own namespace).
//
// Both variants perform, per pair, the operations of bgrid's scalar path in the same order:
// dx = x_i - x_j per axis, r2 = ((dx1 * dx1) + dx2 * dx2) + dx3 * dx3, accept r2 < t,
// r = sqrt(r2), and bgrid::LiuKernel's cubic spline (the AVX2 one lane for lane, with selects
// between operands where the scalar code branches). The distance test may compute x_j - x_i
// instead: the squares are the same, and dx becomes 0 - dx before the kernel where the pair's
// first particle is the candidate. That is x_i - x_j exactly, zeros included: a - b and
// -(b - a) agree except where a = b, which gives +0 and -0, and 0 - (+0) is +0 again (a sign
// flip would give -0, and a gradient component of -0 instead of bgrid's +0).

#if CELL_LIST_AVX2

/// The cubic spline of bgrid::LiuKernel<Dim, kCubicSpline>::evaluate on 4 lanes.
template <int Dim>
inline void cubic4(const bgrid::KernelFactors& f, __m256d r, const __m256d* dx, __m256d& w,
                   __m256d* grad) {
  const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0), two = _mm256_set1_pd(2.0),
                neg = _mm256_set1_pd(-0.0);
  const __m256d h = _mm256_set1_pd(f.h), h2 = _mm256_set1_pd(f.h2),
                factor = _mm256_set1_pd(f.factor), f6 = _mm256_set1_pd(f.f6),
                f6x3 = _mm256_set1_pd(f.f6x3);
  const __m256d q = _mm256_div_pd(r, h);
  const __m256d b1 =
      _mm256_and_pd(_mm256_cmp_pd(q, zero, _CMP_GE_OQ), _mm256_cmp_pd(q, one, _CMP_LE_OQ));
  const __m256d b2 =
      _mm256_and_pd(_mm256_cmp_pd(q, one, _CMP_GT_OQ), _mm256_cmp_pd(q, two, _CMP_LE_OQ));
  const __m256d qq = _mm256_mul_pd(q, q);
  // ((2/3 - q^2) + (q * q^2) * 0.5) * factor
  const __m256d w1 = _mm256_mul_pd(
      _mm256_add_pd(_mm256_sub_pd(_mm256_set1_pd(bgrid::kernel_constants::kTwoThirds), qq),
                    _mm256_mul_pd(_mm256_mul_pd(q, qq), _mm256_set1_pd(0.5))),
      factor);
  const __m256d t = _mm256_sub_pd(two, q);
  const __m256d tt = _mm256_mul_pd(t, t);
  const __m256d w2 = _mm256_mul_pd(f6, _mm256_mul_pd(t, tt));
  // Inner: ((q * 1.5 - 2) * factor) / h^2; outer: -((f6 * 3) * t^2) / h.
  const __m256d num_in =
      _mm256_mul_pd(_mm256_sub_pd(_mm256_mul_pd(q, _mm256_set1_pd(1.5)), two), factor);
  const __m256d num_out = _mm256_xor_pd(_mm256_mul_pd(f6x3, tt), neg);
  const __m256d c =
      _mm256_div_pd(_mm256_blendv_pd(num_out, num_in, b1), _mm256_blendv_pd(h, h2, b1));
  w = _mm256_blendv_pd(_mm256_and_pd(w2, b2), w1, b1);
  const __m256d outer = _mm256_andnot_pd(b1, b2);
  const __m256d live = _mm256_or_pd(b1, b2);
  const __m256d den = _mm256_blendv_pd(one, r, outer);
  for (int d = 0; d < Dim; ++d) {
    const __m256d dxr = _mm256_div_pd(dx[d], den);
    grad[d] = _mm256_and_pd(_mm256_mul_pd(c, _mm256_blendv_pd(dxr, dx[d], b1)), live);
  }
}

/// The batch's pairs: pair_i < pair_j (the sign of dx follows), w and dwdx, onto the sink.
template <int Dim>
inline void flush(const Grid<Dim>& g, Thread<Dim>& th) {
  const int m = th.count;
  const __m256d zero = _mm256_setzero_pd();
  const __m128i one = _mm_set1_epi32(1);
  for (int p = 0; p < m; p += 4) {
    const __m128i iv = _mm_load_si128(reinterpret_cast<const __m128i*>(th.I + p));
    const __m128i jv = _mm_load_si128(reinterpret_cast<const __m128i*>(th.J + p));
    const __m128i swap = _mm_cmpgt_epi32(iv, jv);
    _mm_store_si128(reinterpret_cast<__m128i*>(th.spi + p),
                    _mm_add_epi32(_mm_min_epi32(iv, jv), one));
    _mm_store_si128(reinterpret_cast<__m128i*>(th.spj + p),
                    _mm_add_epi32(_mm_max_epi32(iv, jv), one));
    const __m256d flip = _mm256_castsi256_pd(_mm256_cvtepi32_epi64(swap));
    __m256d dx[Dim], grad[Dim], w;
    for (int d = 0; d < Dim; ++d) {
      const __m256d v = _mm256_load_pd(th.dx[d] + p);
      dx[d] = _mm256_blendv_pd(v, _mm256_sub_pd(zero, v), flip);
    }
    const __m256d r = _mm256_sqrt_pd(_mm256_load_pd(th.r2 + p));
    cubic4<Dim>(g.f, r, dx, w, grad);
    _mm256_store_pd(th.sw + p, w);
    double* out = th.sg + static_cast<std::size_t>(p) * Dim;
    if constexpr (Dim == 1) {
      _mm256_store_pd(out, grad[0]);
    } else if constexpr (Dim == 2) {
      const __m256d lo = _mm256_unpacklo_pd(grad[0], grad[1]);  // a0 b0 a2 b2
      const __m256d hi = _mm256_unpackhi_pd(grad[0], grad[1]);  // a1 b1 a3 b3
      _mm256_store_pd(out, _mm256_permute2f128_pd(lo, hi, 0x20));
      _mm256_store_pd(out + 4, _mm256_permute2f128_pd(lo, hi, 0x31));
    } else {
      alignas(32) double gx[3][4];
      for (int d = 0; d < 3; ++d) _mm256_store_pd(gx[d], grad[d]);
      for (int l = 0; l < 4; ++l)
        for (int d = 0; d < 3; ++d) out[3 * l + d] = gx[d][l];
    }
  }
  emit(th.sink, th.spi, th.spj, th.sw, th.sg, m);
  th.count = 0;
}

/// Runs [b, e) in blocks of 4 candidates: block(b, lanes) with the lanes inside the run, all 4
/// but in the last block. The tail is split off so that full blocks need no mask.
template <class Block>
inline void blocks(int b, int e, Block&& block) {
  for (; b + 4 <= e; b += 4) block(b, 15);
  if (b < e) block(b, (1 << (e - b)) - 1);
}

/// r2 of xa against the 4 candidates at b, and dx per axis.
template <int Dim>
inline __m256d distance4(const Grid<Dim>& g, const __m256d* xa, int b, __m256d* dx) {
  for (int d = 0; d < Dim; ++d) dx[d] = _mm256_sub_pd(xa[d], _mm256_loadu_pd(g.xs[d] + b));
  __m256d r2 = _mm256_mul_pd(dx[0], dx[0]);
  for (int d = 1; d < Dim; ++d) r2 = _mm256_add_pd(r2, _mm256_mul_pd(dx[d], dx[d]));
  return r2;
}

inline __m256d pack64(__m256d v, int mask) {
  const __m256i p = _mm256_load_si256(reinterpret_cast<const __m256i*>(kPack.perm64[mask]));
  return _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(v), p));
}
inline __m128i pack32(__m128i v, int mask) {
  const __m256i p = _mm256_load_si256(reinterpret_cast<const __m256i*>(kPack.perm32[mask]));
  return _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(_mm256_castsi128_si256(v), p));
}

/// Any order: tests a's coordinates against the run [b, e) of sorted positions and left-packs
/// the accepted candidates into the batch. Nothing branches on the outcome (which half the
/// blocks would mispredict): the 4 lanes are always stored, and the count moves by the accepted.
template <int Dim>
inline void test_run_any(const Grid<Dim>& g, Thread<Dim>& th, const __m256d* xa, int ida, int a,
                         int b, int e) {
  const __m256d tv = _mm256_set1_pd(g.t);
  int* counts = th.counts.data() - th.base;
  const __m128i iv = _mm_set1_epi32(ida);
  int total = 0;
  blocks(b, e, [&](int k, int lanes) {
    __m256d dx[Dim];
    const __m256d r2 = distance4(g, xa, k, dx);
    const int mask = _mm256_movemask_pd(_mm256_cmp_pd(r2, tv, _CMP_LT_OQ)) & lanes;
    const int c = th.count;
    for (int d = 0; d < Dim; ++d) _mm256_storeu_pd(th.dx[d] + c, pack64(dx[d], mask));
    _mm256_storeu_pd(th.r2 + c, pack64(r2, mask));
    const __m128i ids = _mm_loadu_si128(reinterpret_cast<const __m128i*>(g.id + k));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(th.J + c), pack32(ids, mask));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(th.I + c), iv);
    // countiac of the candidates: 1 in each accepted lane (counts has 4 entries of padding).
    __m128i* cb = reinterpret_cast<__m128i*>(counts + k);
    _mm_storeu_si128(
        cb, _mm_add_epi32(_mm_loadu_si128(cb),
                          _mm_load_si128(reinterpret_cast<const __m128i*>(kPack.ones[mask]))));
    const int n = __builtin_popcount(mask);
    total += n;
    th.count = c + n;
    if (th.count > kBatch - 4) flush(g, th);
  });
  counts[a] += total;
}

/// Canonical order: tests i's coordinates against the run [b, e); left-packs the candidates
/// with j > i into the partner buffer (np of them so far) and returns the accepted ones of any
/// index (i itself included), whose number is countiac(i) + 1. Branch-free like test_run_any.
template <int Dim>
inline int test_run_canonical(const Grid<Dim>& g, Thread<Dim>& th, const __m256d* xi, int i, int b,
                              int e, int& np) {
  const __m256d tv = _mm256_set1_pd(g.t);
  const __m128i iv = _mm_set1_epi32(i);
  int accepted = 0;
  th.reserve_partners(np + (e - b) + 8);
  double* pdx[Dim];
  for (int d = 0; d < Dim; ++d) pdx[d] = th.pdx[d].data();
  double* pr2 = th.pr2.data();
  int* pj = th.pj.data();
  blocks(b, e, [&](int k, int lanes) {
    __m256d dx[Dim];
    const __m256d r2 = distance4(g, xi, k, dx);
    const int all = _mm256_movemask_pd(_mm256_cmp_pd(r2, tv, _CMP_LT_OQ)) & lanes;
    accepted += __builtin_popcount(all);
    const __m128i ids = _mm_loadu_si128(reinterpret_cast<const __m128i*>(g.id + k));
    const int mask = all & _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpgt_epi32(ids, iv)));
    for (int d = 0; d < Dim; ++d) _mm256_storeu_pd(pdx[d] + np, pack64(dx[d], mask));
    _mm256_storeu_pd(pr2 + np, pack64(r2, mask));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(pj + np), pack32(ids, mask));
    np += __builtin_popcount(mask);
  });
  return accepted;
}

/// Canonical order: one particle's np partners into the batch in order of j. Each partner's
/// place is its rank, the number of partners with a smaller j (8 compared at once), so the sort
/// has no data-dependent branch; many partners (a dense clump) go through the insertion sort.
template <int Dim, class Flush>
inline void append_ranked(Thread<Dim>& th, int i, int np, Flush&& flush) {
  constexpr int kRankMax = 64;
  if (np > kRankMax) {
    append_sorted(th, i, np, flush);
    return;
  }
  if (th.count + np > kBatch) flush();
  int* pj = th.pj.data();
  for (int k = np; k < np + 8; ++k) pj[k] = 0x7fffffff;  // never smaller than a j
  const int c = th.count;
  for (int k = 0; k < np; ++k) {
    const __m256i jk = _mm256_set1_epi32(pj[k]);
    int rank = 0;
    for (int m = 0; m < np; m += 8)
      rank += __builtin_popcount(_mm256_movemask_ps(_mm256_castsi256_ps(
          _mm256_cmpgt_epi32(jk, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(pj + m))))));
    const int dst = c + rank;
    th.I[dst] = i;
    th.J[dst] = pj[k];
    for (int d = 0; d < Dim; ++d) th.dx[d][dst] = th.pdx[d][k];
    th.r2[dst] = th.pr2[k];
  }
  th.count = c + np;
}

#else  // the baseline instruction set: the same loops, one candidate at a time

template <int Dim>
inline void flush(const Grid<Dim>& g, Thread<Dim>& th) {
  using K = bgrid::LiuKernel<Dim, bgrid::KernelType::kCubicSpline>;
  const int m = th.count;
  for (int p = 0; p < m; ++p) {
    const bool swap = th.I[p] > th.J[p];
    th.spi[p] = (swap ? th.J[p] : th.I[p]) + 1;
    th.spj[p] = (swap ? th.I[p] : th.J[p]) + 1;
    double dx[Dim];
    for (int d = 0; d < Dim; ++d) dx[d] = swap ? 0.0 - th.dx[d][p] : th.dx[d][p];
    K::evaluate(std::sqrt(th.r2[p]), dx, g.f, th.sw[p], th.sg + static_cast<std::size_t>(p) * Dim);
  }
  emit(th.sink, th.spi, th.spj, th.sw, th.sg, m);
  th.count = 0;
}

template <int Dim>
inline void test_run_any(const Grid<Dim>& g, Thread<Dim>& th, const double* xa, int ida, int a,
                         int b, int e) {
  int* counts = th.counts.data() - th.base;
  for (; b < e; ++b) {
    double dx[Dim];
    for (int d = 0; d < Dim; ++d) dx[d] = xa[d] - g.xs[d][b];
    double r2 = dx[0] * dx[0];
    for (int d = 1; d < Dim; ++d) r2 = r2 + dx[d] * dx[d];
    if (!(r2 < g.t)) continue;
    const int c = th.count;
    for (int d = 0; d < Dim; ++d) th.dx[d][c] = dx[d];
    th.r2[c] = r2;
    th.I[c] = ida;
    th.J[c] = g.id[b];
    th.count = c + 1;
    ++counts[a];
    ++counts[b];
    if (th.count == kBatch) flush(g, th);
  }
}

template <int Dim>
inline int test_run_canonical(const Grid<Dim>& g, Thread<Dim>& th, const double* xi, int i, int b,
                              int e, int& np) {
  int accepted = 0;
  th.reserve_partners(np + (e - b) + 8);
  for (; b < e; ++b) {
    double dx[Dim];
    for (int d = 0; d < Dim; ++d) dx[d] = xi[d] - g.xs[d][b];
    double r2 = dx[0] * dx[0];
    for (int d = 1; d < Dim; ++d) r2 = r2 + dx[d] * dx[d];
    if (!(r2 < g.t)) continue;
    ++accepted;
    if (g.id[b] <= i) continue;
    for (int d = 0; d < Dim; ++d) th.pdx[d][np] = dx[d];
    th.pr2[np] = r2;
    th.pj[np] = g.id[b];
    ++np;
  }
  return accepted;
}

#endif

/// Any order over the cells [c0, c1): each particle against the rest of its own cell and the next
/// one (one run), then the runs of the half stencil.
template <int Dim>
void search_any(const Grid<Dim>& g, Thread<Dim>& th, int c0, int c1) {
  int lo[9], hi[9];
  Stencil<Dim>::half(g, lo, hi);
  constexpr int runs = Dim == 1 ? 0 : (Dim == 2 ? 1 : 4);  // a constant: the loops unroll
  double candidates = 0.0;
  for (int c = c0; c < c1; ++c) {
    const int k0 = g.start[c], k1 = g.start[c + 1];
    if (k0 == k1) continue;
    const int own_end = g.start[c + 2];
    int rb[4], re[4], span = 0;
    for (int k = 0; k < runs; ++k) {
      rb[k] = g.start[c + lo[k]];
      re[k] = g.start[c + hi[k]];
      span += re[k] - rb[k];
    }
    candidates += static_cast<double>(k1 - k0) * span +
                  0.5 * static_cast<double>(k1 - k0) * (k1 - k0 - 1) +
                  static_cast<double>(k1 - k0) * (own_end - k1);
    for (int a = k0; a < k1; ++a) {
#if CELL_LIST_AVX2
      __m256d xa[Dim];
      for (int d = 0; d < Dim; ++d) xa[d] = _mm256_set1_pd(g.xs[d][a]);
#else
      double xa[Dim];
      for (int d = 0; d < Dim; ++d) xa[d] = g.xs[d][a];
#endif
      const int ida = g.id[a];
      test_run_any(g, th, xa, ida, a, a + 1, own_end);
      for (int k = 0; k < runs; ++k) test_run_any(g, th, xa, ida, a, rb[k], re[k]);
    }
  }
  if (th.count) flush(g, th);
  th.candidates += candidates;
}

/// Canonical order over the particles [i0, i1) in their own order: the full stencil (3, 9 or 27
/// cells as 1, 3 or 9 runs), partners j > i sorted, countiac(i) from all accepted candidates.
template <int Dim>
void search_canonical(const Grid<Dim>& g, Thread<Dim>& th, int i0, int i1, int* countiac) {
  int lo[9], hi[9];
  Stencil<Dim>::full(g, lo, hi);
  constexpr int runs = Dim == 1 ? 1 : (Dim == 2 ? 3 : 9);  // a constant: the loops unroll
  double candidates = 0.0;
  auto do_flush = [&] { flush(g, th); };
  for (int i = i0; i < i1; ++i) {
    const int c = g.cell[i];
    const double* x = g.x + static_cast<std::size_t>(i) * Dim;
#if CELL_LIST_AVX2
    __m256d xi[Dim];
    for (int d = 0; d < Dim; ++d) xi[d] = _mm256_set1_pd(x[d]);
#else
    const double* xi = x;
#endif
    int np = 0, accepted = 0;
    for (int k = 0; k < runs; ++k) {
      const int b = g.start[c + lo[k]], e = g.start[c + hi[k]];
      candidates += e - b;
      accepted += test_run_canonical(g, th, xi, i, b, e, np);
    }
    countiac[i] = accepted - 1;  // i itself is in its own cell at distance 0
#if CELL_LIST_AVX2
    append_ranked(th, i, np, do_flush);
#else
    append_sorted(th, i, np, do_flush);
#endif
  }
  if (th.count) flush(g, th);
  th.candidates += candidates;
}

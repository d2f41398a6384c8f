// The dense pheromone scan over the window rows, 8 neighbouring cells at a time, written once with
// GCC vector types and compiled twice by camera.cpp: for the x86-64 baseline (SSE2, where each
// 8-lane operation becomes two 4-lane ones) and for AVX2. Both compile the same IEEE single
// operations lane by lane (no contraction, no reassociation), so every lane and every sum is
// bit-identical whatever kernel the machine runs.
//
// Before including: CAMERA_ROWS_NAME (the function's name) and CAMERA_SIMD (the simd_lanes.h
// namespace of the build: its sqrt and any).

// The cells of window rows [first, end) (camera.cpp, DenseRows: each row's bits are window columns,
// 8-groups at dxs) that count: in 4.5..30 cm, not hidden by one of the occluders in the row's set
// (bit k: occ's k-th, floor shadow in sh); their contributions are added to `acc` lane by lane
// (camera.cpp, Lanes8). kOmni, kNarrow: which window's sums and counts are wanted; with the omni
// window not wanted, cells outside the narrow one are dropped first (before the square root), and
// groups without one are skipped; they would only have added zeros to the narrow sums.
template <bool kOmni, bool kNarrow>
static inline void CAMERA_ROWS_NAME(const float* dxs, const DenseRows& rows, int first, int end,
                                    const Occluders& occ, const Shadows& sh, float c, float sn,
                                    Lanes8& acc) {
  static_assert(kOmni || kNarrow, "one window at least");
  const float t0 = static_cast<float>(kFloorT0);
  const float kMin = static_cast<float>(rm41::kBlobMinDistanceCm);
  const float kMax = static_cast<float>(rm41::kBlobMaxDistanceCm);
  const I8 lane_bit = {1, 2, 4, 8, 16, 32, 64, 128};
  const I8 abs_mask = I8{} + 0x7FFFFFFF;
  F8 ox = acc.ox, oy = acc.oy, nx = acc.nx, ny = acc.ny;
  I8 no = acc.no, nn = acc.nn;
  for (int row = first; row < end; ++row) {
    const float dy = rows.dy[row];
    const uint64_t near = rows.near[row];
    uint64_t bits = rows.bits[row];
    const float dy2 = dy * dy, dysn = dy * sn, dyc = dy * c, t0dy = t0 * dy;
    while (bits) {
      const int g = __builtin_ctzll(bits) / 8;
      const int byte = static_cast<int>(bits >> (8 * g) & 0xFF);
      bits &= ~(uint64_t{0xFF} << (8 * g));
      const float* p = dxs + 8 * g;
      F8 dx;
      __builtin_memcpy(&dx, p, sizeof dx);
      const F8 d2 = dx * dx + dy2;
      I8 ok = ((I8{} + byte) & lane_bit) != 0;
      // Groups whose cells are all surely out of range are skipped on d2 alone: a branch that does
      // not wait for the square root. The exact test on dcm below decides every other cell.
      if (!CAMERA_SIMD::any(ok & (d2 >= kInnerSkip2) & (d2 <= kOuterSkip2))) continue;
      const F8 xr = dx * c + dysn;
      const F8 yr = dyc - dx * sn;
      const F8 abs_yr = reinterpret_cast<F8>(reinterpret_cast<I8>(yr) & abs_mask);
      const I8 narrow_lane = (xr > 0.0f) & (abs_yr <= kTanNarrow * xr);
      if (!kOmni) {
        ok &= narrow_lane;
        if (!CAMERA_SIMD::any(ok)) continue;
      }
      F8 d;
      CAMERA_SIMD::sqrt(d, d2);
      const F8 dcm = d * 100.0f;
      ok &= (dcm >= kMin) & (dcm <= kMax);
      // hidden_by_robots, lane by lane; occluders whose floor shadow misses the group's x range
      // [p[0], p[7]] (padding lanes hold 1 m, beyond every shadow) cannot hide any of its cells.
      const float lo = p[0], hi = p[7] > p[0] ? p[7] : p[0];
      const F8 t0d2 = t0 * d2, r2d2 = kRadius2 * d2, ax = t0 * dx;
      for (uint64_t set = near; set != 0; set &= set - 1) {
        const int k = __builtin_ctzll(set);
        if (sh.x1[k] < lo || sh.x0[k] > hi) continue;
        const float ux = occ.ux[k], uy = occ.uy[k];
        const F8 dot = ux * dx + uy * dy;
        const F8 ex = ax - ux;
        const float ey = t0dy - uy;
        const I8 near_end = ex * ex + ey * ey < kRadius2;
        const F8 fx = dx - ux;
        const float fy = dy - uy;
        const I8 far_end = fx * fx + fy * fy < kRadius2;
        const F8 cross = ux * dy - uy * dx;
        const I8 middle = cross * cross < r2d2;
        const I8 first = dot <= t0d2, last = dot >= d2;
        const I8 rest = (last & far_end) | (~last & middle);
        const I8 hit = (first & near_end) | (~first & rest);
        ok &= ~((dot > 0.0f) & hit);
      }
      if (!CAMERA_SIMD::any(ok)) continue;
      const F8 w = reinterpret_cast<F8>(reinterpret_cast<I8>(1.0f / ((dcm + 1.0f) * d)) & ok);
      if (kOmni) {
        ox += w * dx;
        oy += w * dy;
        no -= ok;
      }
      if (kNarrow) {
        const I8 nar = ok & narrow_lane;
        const F8 wn = reinterpret_cast<F8>(reinterpret_cast<I8>(w) & nar);
        nx += wn * xr;
        ny += wn * yr;
        nn -= nar;
      }
    }
  }
  acc.ox = ox, acc.oy = oy, acc.nx = nx, acc.ny = ny, acc.no = no, acc.nn = nn;
}

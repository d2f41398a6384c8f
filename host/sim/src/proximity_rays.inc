// The proximity rays of one robot 4 at a time, one ray per lane, written once with GCC vector
// types and compiled twice by sensors.cpp: for the x86-64 baseline (SSE2, where each 4-lane double
// operation becomes two 2-lane ones) and for AVX2. Every lane computes exactly
// the arithmetic of the scalar ray_box and ray_disc (the same expressions in the same order, IEEE
// division and square root, no contraction); their branches become lane selects, so the distance
// of each ray is bit-identical to the scalar one, and so is the minimum over the obstacles.
//
// Before including: PROXIMITY_RAYS_NAME (the function's name), PROXIMITY_SIMD (the simd_lanes.h
// namespace of the build: its sqrt and any) and PROXIMITY_ABS4(v) (|v| lane by lane, given
// kAbsMask4).

// All rays, in two groups of 4: rays [first, first + 4).
static void PROXIMITY_RAYS_NAME(const RayScene& q, double out[rm41::kProximityCount]) {
  for (int first = 0; first < rm41::kProximityCount; first += 4) {
    const M4 kAbsMask4 = M4{} + 0x7FFFFFFFFFFFFFFFll;
    const D4 miss = D4{} + kMiss, range = D4{} + kProximityRangeM, zero = D4{};
    D4 rc, rs;
    __builtin_memcpy(&rc, kRays.c + first, sizeof rc);
    __builtin_memcpy(&rs, kRays.s + first, sizeof rs);
    // Directions and origins as in rays_scalar: u = R(heading) (cos, sin) of the ray angle.
    const D4 ux = q.c * rc - q.sn * rs, uy = q.sn * rc + q.c * rs;
    const D4 ox = q.x + kProximityRingM * ux, oy = q.y + kProximityRingM * uy;
    D4 best = miss;
    for (int w = 0; w < q.wall_count; ++w) {
      const WallBox& b = *q.walls[w];
      const D4 rx = ox - b.cx, ry = oy - b.cy;
      const D4 l0 = rx * b.nx + ry * b.ny, l1 = rx * b.tx + ry * b.ty;
      const D4 d0 = ux * b.nx + uy * b.ny, d1 = ux * b.tx + uy * b.ty;
      // ray_box's front-face case: |l0| > h0; leaving (l0 d0 >= 0) misses; otherwise the face's
      // distance t misses beyond the range and hits when within the face's length.
      const M4 front = PROXIMITY_ABS4(l0) > b.hx;
      const M4 leaving = l0 * d0 >= 0.0;
      const D4 face = l0 > 0.0 ? D4{} + b.hx : D4{} - b.hx;
      const D4 t = (face - l0) / d0;
      const M4 far = t > range;
      const M4 front_miss = front & (leaving | far);
      const M4 front_hit = front & ~leaving & ~far & (PROXIMITY_ABS4(l1 + t * d1) <= b.hy);
      D4 dist = front_hit ? t : miss;
      const M4 slab = ~(front_miss | front_hit);
      if (PROXIMITY_SIMD::any(slab)) {
        // ray_box's slab test: t0 = 0 and t1 = range narrowed by each axis whose direction is not
        // (nearly) parallel to it; a parallel axis misses when the origin is outside its slab.
        D4 t0 = zero, t1 = range;
        M4 out_of_slab = M4{};
        const D4 l[2] = {l0, l1}, d[2] = {d0, d1};
        const double h[2] = {b.hx, b.hy};
        for (int a = 0; a < 2; ++a) {
          const M4 parallel = PROXIMITY_ABS4(d[a]) < 1e-12;
          out_of_slab |= parallel & (PROXIMITY_ABS4(l[a]) > h[a]);
          const D4 ta = (-h[a] - l[a]) / d[a], tb = (h[a] - l[a]) / d[a];
          const M4 swap = ta > tb;
          const D4 lo = swap ? tb : ta, hi = swap ? ta : tb;
          const D4 n0 = t0 < lo ? lo : t0, n1 = hi < t1 ? hi : t1;  // std::max, std::min
          t0 = parallel ? t0 : n0;
          t1 = parallel ? t1 : n1;
        }
        // The scalar test stops at the first axis with t0 > t1; t0 only grows and t1 only shrinks,
        // so testing after both axes gives the same answer.
        const D4 slab_dist = (out_of_slab | (t0 > t1)) ? miss : t0;
        dist = slab ? slab_dist : dist;
      }
      best = dist < best ? dist : best;  // std::min(best, dist)
    }
    const double r2 = kBodyRadiusM * kBodyRadiusM;
    for (int k = 0; k < q.disc_count; ++k) {
      const D4 mx = ox - q.qx[k], my = oy - q.qy[k];
      const D4 bb = mx * ux + my * uy, cc = mx * mx + my * my - r2;
      const D4 disc = bb * bb - cc;
      D4 root;
      PROXIMITY_SIMD::sqrt(root, disc);
      const D4 t = -bb - root;
      // ray_disc: 0 from inside; a miss when moving away, when the line misses, or beyond range.
      const M4 hit = ~(bb > 0.0) & ~(disc < 0.0) & (t <= range);
      const D4 dist = cc <= 0.0 ? zero : (hit ? t : miss);
      best = dist < best ? dist : best;
    }
    __builtin_memcpy(out + first, &best, sizeof best);
  }
}

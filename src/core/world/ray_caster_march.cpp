// The RayCaster's traversal: one Amanatides-Woo DDA that runs at three levels (voxels, 4^3 bricks,
// 16^3 superblocks) and switches level as the ray enters or leaves structure.
//
// Start values are castRay's (OccupancyOcTreeBase.hxx), operation for operation:
//   tMax[i] = (keyToCoord(key[i]) + step[i] * res / 2 - origin[i]) / dir[i],  tDelta[i] = res / |dir[i]|.
// They are then held in 64-bit fixed point (2^-36 m), which makes the step branch-free (integer
// compare + masks, no mispredicted branches), keeps exact ties exact and makes level changes exact
// integer arithmetic: going up, the coarse cell's exit is k more fine widths beyond the fine cell's
// exit; going down, the fine cell is found from how many fine widths remain before the coarse exit.
// Compared with castRay's double sums this can only matter for rays passing within ~1e-10 m of a
// voxel edge.
#include "romeo/core/world/ray_caster.h"

#include <algorithm>
#include <cmath>

namespace romeo
{
namespace
{
using Fix = std::int64_t;
constexpr int kTreeMaxVal = 32768;
constexpr double kScale = 68719476736.0;    // fixed-point units per metre (2^36)
constexpr double kCapMetres = RayCaster::kMaxRange;  // 2^20 m: keeps fixed-point sums below 2^62
constexpr Fix kNever = Fix(1) << 62;        // boundary time of an axis the ray does not cross

// One DDA step at the current level: picks the axis with the earliest boundary (ties to the higher
// axis, as castRay's nested '<' tests), returns that time, advances the axis's time and cell.
inline Fix step(Fix& t0, Fix& t1, Fix& t2, Fix d0, Fix d1, Fix d2, int& c0, int& c1, int& c2, int s0, int s1,
                int s2, int& e)
{
  const bool lt01 = t0 < t1, lt02 = t0 < t2, lt12 = t1 < t2;
  const bool x = lt01 && lt02;
  const bool y = !lt01 && lt12;
  const Fix mx = -static_cast<Fix>(x), my = -static_cast<Fix>(y), mz = ~(mx | my);
  const Fix t = (t0 & mx) | (t1 & my) | (t2 & mz);
  t0 += d0 & mx;
  t1 += d1 & my;
  t2 += d2 & mz;
  c0 += s0 & static_cast<int>(mx);
  c1 += s1 & static_cast<int>(my);
  c2 += s2 & static_cast<int>(mz);
  e = static_cast<int>(y) + 2 * static_cast<int>(mz & 1);
  return t;
}

// Up one level: the coarse cell's exit along an axis lies (cells left) fine widths further on.
inline void ascend(Fix& t, Fix& d, int c, int s)
{
  t += (s > 0 ? 3 - c : c) * d;  // d == 0 on axes the ray does not cross
  d <<= 2;
}

// Down one level after entering the coarse cell across axis `entry` at time `now`. On the other axes
// the fine cell is the one whose exit lies j whole fine widths before the coarse cell's exit. If a
// fine boundary of a higher axis falls exactly at `now`, castRay (which breaks ties towards the
// higher axis) would have crossed it before `entry`, so it counts as crossed.
inline void descend(Fix& t, Fix& d, int& c, int s, int axis, int entry, Fix now)
{
  if (s == 0)
    return;  // the cell index on a constant axis never changes and is kept valid at every level
  d >>= 2;
  if (axis == entry)
  {
    c = s > 0 ? 0 : 3;
    t = now + d;
    return;
  }
  const Fix r = t - now;  // >= 0: `now` was the earliest boundary
  Fix j = static_cast<Fix>(static_cast<double>(r) / static_cast<double>(d));
  j -= j * d > r;        // exact floor(r / d) despite the rounded division
  j += (j + 1) * d <= r;
  if (axis > entry && j * d == r)
    --j;
  j = std::max<Fix>(0, std::min<Fix>(3, j));
  c = s > 0 ? 3 - static_cast<int>(j) : static_cast<int>(j);
  t -= j * d;
}
}  // namespace

double RayCaster::march(const Eigen::Vector3d& o, const double d[3], double t_start, double max_range,
                        int idx[3]) const
{
  int s[3];
  Fix tb[3], dl[3];
  for (int a = 0; a < 3; ++a)
  {
    s[a] = d[a] > 0.0 ? 1 : (d[a] < 0.0 ? -1 : 0);
    tb[a] = kNever;
    dl[a] = 0;
    if (s[a] == 0)
      continue;
    double border = (static_cast<double>(idx[a] + key_min_[a] - kTreeMaxVal) + 0.5) * resolution_;
    border += static_cast<double>(s[a] * resolution_ * 0.5);
    const double tmax = (border - o[a]) / d[a];
    const double tdelta = resolution_ / std::fabs(d[a]);
    if (!(tmax < kCapMetres))
    {
      s[a] = 0;  // never reaches its first boundary inside any grid: treat as constant
      continue;
    }
    tb[a] = static_cast<Fix>(tmax * kScale + 0.5);
    dl[a] = static_cast<Fix>(std::min(tdelta, kCapMetres) * kScale + 0.5);
  }
  const int s0 = s[0], s1 = s[1], s2 = s[2];
  Fix t0 = tb[0], t1 = tb[1], t2 = tb[2];
  Fix d0 = dl[0], d1 = dl[1], d2 = dl[2];
  const Fix t_end = static_cast<Fix>(std::min(max_range, kCapMetres) * kScale + 0.5);
  Fix t = static_cast<Fix>(t_start * kScale + 0.5);

  // Cell indices: voxel within brick (l), brick within superblock (b), superblock (S).
  int l0 = idx[0] & 3, l1 = idx[1] & 3, l2 = idx[2] & 3;
  int b0 = (idx[0] >> 2) & 3, b1 = (idx[1] >> 2) & 3, b2 = (idx[2] >> 2) & 3;
  int S0 = idx[0] >> 4, S1 = idx[1] >> 4, S2 = idx[2] >> 4;
  const int ns0 = ns_[0], ns1 = ns_[1], ns2 = ns_[2];
  const std::uint64_t* const super_bits = super_bits_.data();
  const std::uint64_t* const masks = masks_.data();
  const std::uint32_t* const bases = bases_.data();
  const std::uint64_t* const bricks = bricks_.data();
  auto superIndex = [&]() {
    return static_cast<std::size_t>(S0) + static_cast<std::size_t>(ns0) * (S1 + static_cast<std::size_t>(ns1) * S2);
  };
  // The range reported for a hit voxel is recomputed in double from its faces (the slab entry),
  // so it carries no fixed-point drift (~1e-9 m over a few hundred steps otherwise).
  auto entryRange = [&](const int v[3]) -> double {
    double entry = t_start;
    for (int a = 0; a < 3; ++a)
      if (s[a] != 0)
      {
        const double face = grid_min_[a] + (v[a] + (s[a] > 0 ? 0 : 1)) * resolution_;
        entry = std::max(entry, (face - o[a]) / d[a]);
      }
    return entry <= max_range ? entry : -1.0;
  };
  // Leaving the grid across axis e: unknown space beyond, a hit only for the occupied policy.
  auto leave = [&](int e, bool voxel_level) -> double {
    if (config_.unknown_space != UnknownSpace::Occupied)
      return -1.0;
    const int v[3] = { 16 * S0 + 4 * b0 + l0, 16 * S1 + 4 * b1 + l1, 16 * S2 + 4 * b2 + l2 };
    const double tm = static_cast<double>(t) / kScale;
    for (int a = 0; a < 3; ++a)
    {
      if (a == e)
        idx[a] = s[a] > 0 ? n_[a] : -1;
      else if (voxel_level || s[a] == 0)
        idx[a] = v[a];
      else
      {
        const double g = std::floor((o[a] + tm * d[a] - grid_min_[a]) * resolution_factor_);
        idx[a] = static_cast<int>(std::min<double>(n_[a] - 1, std::max(0.0, g)));
      }
    }
    return entryRange(idx);
  };

  std::size_t si = superIndex();
  std::uint64_t mask = masks[si];
  std::uint64_t word = 0;
  int e = 0;
  enum class Level
  {
    Voxel,
    Brick,
    Super
  } level;
  const int first_brick = b0 | (b1 << 2) | (b2 << 4);
  if ((mask >> first_brick) & 1)
  {
    word = bricks[bases[si] + first_brick];
    level = Level::Voxel;
  }
  else
  {
    ascend(t0, d0, l0, s0);
    ascend(t1, d1, l1, s1);
    ascend(t2, d2, l2, s2);
    level = Level::Brick;
    if (mask == 0)
    {
      ascend(t0, d0, b0, s0);
      ascend(t1, d1, b1, s1);
      ascend(t2, d2, b2, s2);
      level = Level::Super;
    }
  }

  for (;;)
  {
    if (level == Level::Voxel)
    {
      for (;;)
      {
        if ((word >> (l0 | (l1 << 2) | (l2 << 4))) & 1)
        {
          idx[0] = 16 * S0 + 4 * b0 + l0;
          idx[1] = 16 * S1 + 4 * b1 + l1;
          idx[2] = 16 * S2 + 4 * b2 + l2;
          return entryRange(idx);
        }
        t = step(t0, t1, t2, d0, d1, d2, l0, l1, l2, s0, s1, s2, e);
        if (t > t_end)
          return -1.0;
        if (((l0 | l1 | l2) & ~3) == 0)
          continue;
        // Into the next brick across e.
        l0 &= 3;
        l1 &= 3;
        l2 &= 3;
        b0 += e == 0 ? s0 : 0;
        b1 += e == 1 ? s1 : 0;
        b2 += e == 2 ? s2 : 0;
        if ((b0 | b1 | b2) & ~3)
        {
          b0 &= 3;
          b1 &= 3;
          b2 &= 3;
          S0 += e == 0 ? s0 : 0;
          S1 += e == 1 ? s1 : 0;
          S2 += e == 2 ? s2 : 0;
          if (static_cast<unsigned>(S0) >= static_cast<unsigned>(ns0) ||
              static_cast<unsigned>(S1) >= static_cast<unsigned>(ns1) ||
              static_cast<unsigned>(S2) >= static_cast<unsigned>(ns2))
            return leave(e, true);
          si = superIndex();
          mask = masks[si];
        }
        const int lb = b0 | (b1 << 2) | (b2 << 4);
        if ((mask >> lb) & 1)
        {
          word = bricks[bases[si] + lb];
          continue;
        }
        ascend(t0, d0, l0, s0);
        ascend(t1, d1, l1, s1);
        ascend(t2, d2, l2, s2);
        level = Level::Brick;
        if (mask == 0)
        {
          ascend(t0, d0, b0, s0);
          ascend(t1, d1, b1, s1);
          ascend(t2, d2, b2, s2);
          level = Level::Super;
        }
        break;
      }
    }
    else if (level == Level::Brick)
    {
      for (;;)
      {
        t = step(t0, t1, t2, d0, d1, d2, b0, b1, b2, s0, s1, s2, e);
        if (t > t_end)
          return -1.0;
        if ((b0 | b1 | b2) & ~3)
        {
          b0 &= 3;
          b1 &= 3;
          b2 &= 3;
          S0 += e == 0 ? s0 : 0;
          S1 += e == 1 ? s1 : 0;
          S2 += e == 2 ? s2 : 0;
          if (static_cast<unsigned>(S0) >= static_cast<unsigned>(ns0) ||
              static_cast<unsigned>(S1) >= static_cast<unsigned>(ns1) ||
              static_cast<unsigned>(S2) >= static_cast<unsigned>(ns2))
            return leave(e, false);
          si = superIndex();
          mask = masks[si];
          if (mask == 0)
          {
            ascend(t0, d0, b0, s0);
            ascend(t1, d1, b1, s1);
            ascend(t2, d2, b2, s2);
            level = Level::Super;
            break;
          }
        }
        const int lb = b0 | (b1 << 2) | (b2 << 4);
        if ((mask >> lb) & 1)
        {
          descend(t0, d0, l0, s0, 0, e, t);
          descend(t1, d1, l1, s1, 1, e, t);
          descend(t2, d2, l2, s2, 2, e, t);
          word = bricks[bases[si] + lb];
          level = Level::Voxel;
          break;
        }
      }
    }
    else
    {
      for (;;)
      {
        t = step(t0, t1, t2, d0, d1, d2, S0, S1, S2, s0, s1, s2, e);
        if (t > t_end)
          return -1.0;
        if (static_cast<unsigned>(S0) >= static_cast<unsigned>(ns0) ||
            static_cast<unsigned>(S1) >= static_cast<unsigned>(ns1) ||
            static_cast<unsigned>(S2) >= static_cast<unsigned>(ns2))
          return leave(e, false);
        si = superIndex();
        if (!((super_bits[si >> 6] >> (si & 63)) & 1))
          continue;
        mask = masks[si];
        descend(t0, d0, b0, s0, 0, e, t);
        descend(t1, d1, b1, s1, 1, e, t);
        descend(t2, d2, b2, s2, 2, e, t);
        const int lb = b0 | (b1 << 2) | (b2 << 4);
        if ((mask >> lb) & 1)
        {
          descend(t0, d0, l0, s0, 0, e, t);
          descend(t1, d1, l1, s1, 1, e, t);
          descend(t2, d2, l2, s2, 2, e, t);
          word = bricks[bases[si] + lb];
          level = Level::Voxel;
        }
        else
          level = Level::Brick;
        break;
      }
    }
  }
}

}  // namespace romeo

#include "gopla/geometry/sampling.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "gopla/kernel/error.hpp"

namespace gopla::geometry {
namespace {

using Index = Eigen::Index;

// Stable LSD radix sort of 32-bit keys, returning the permutation (11-bit
// digits; only as many passes as the largest key needs).
std::vector<std::uint32_t> radix_order(const std::vector<std::uint32_t>& keys) {
  const std::size_t n = keys.size();
  std::vector<std::uint32_t> order(n), next(n);
  std::iota(order.begin(), order.end(), 0U);
  const std::uint32_t largest = keys.empty() ? 0 : *std::max_element(keys.begin(), keys.end());
  const int bits = std::bit_width(largest);
  constexpr int kDigit = 11;
  std::vector<std::uint32_t> count(std::size_t{1} << kDigit);
  for (int shift = 0; shift < bits; shift += kDigit) {
    std::fill(count.begin(), count.end(), 0U);
    for (std::size_t i = 0; i < n; ++i) ++count[(keys[i] >> shift) & ((1U << kDigit) - 1)];
    std::uint32_t sum = 0;
    for (auto& c : count) sum += std::exchange(c, sum);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t k = order[i];
      next[count[(keys[k] >> shift) & ((1U << kDigit) - 1)]++] = k;
    }
    order.swap(next);
  }
  return order;
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// Spreads the low 10 bits of v so that there are two zero bits between each.
std::uint32_t spread_bits_10(std::uint32_t v) {
  v &= 0x3FFU;
  v = (v | (v << 16)) & 0x030000FFU;
  v = (v | (v << 8)) & 0x0300F00FU;
  v = (v | (v << 4)) & 0x030C30C3U;
  v = (v | (v << 2)) & 0x09249249U;
  return v;
}

// Axis-aligned boxes as structure-of-arrays, with the largest distance-to-
// samples of the points inside each, padded to a multiple of 4 with empty boxes
// (never changed, max -inf) so that they are tested four at a time.
struct Boxes {
  std::vector<float> lo_x, lo_y, lo_z, hi_x, hi_y, hi_z, max;

  // n real boxes (max +inf: not yet measured), padded to at least `capacity`.
  void resize(std::size_t n, std::size_t capacity = 0) {
    const std::size_t padded = (std::max(n, capacity) + 3) / 4 * 4;
    constexpr float kInf = std::numeric_limits<float>::infinity();
    for (auto* v : {&lo_x, &lo_y, &lo_z}) v->assign(padded, kInf);
    for (auto* v : {&hi_x, &hi_y, &hi_z}) v->assign(padded, -kInf);
    max.assign(padded, -kInf);
    std::fill(max.begin(), max.begin() + static_cast<std::ptrdiff_t>(n), kInf);
  }

  // Bit j set when box i + j (i a multiple of 4) may hold a point nearer to
  // (sx, sy, sz) than to the samples so far, i.e. is not provably unchanged.
  // Rounding is monotone, so the float box distance (same operations, same
  // order) never exceeds a float point distance; the margin also covers a
  // compiler contracting one of them into FMAs. A skip never changes the result.
  [[nodiscard]] unsigned may_change4(std::size_t i, float sx, float sy, float sz) const {
    constexpr float kSkipScale = 1.0f - 1e-5f;
#if defined(__SSE2__)
    const __m128 zero = _mm_setzero_ps();
    const __m128 vx = _mm_set1_ps(sx), vy = _mm_set1_ps(sy), vz = _mm_set1_ps(sz);
    const __m128 dx = _mm_max_ps(
        _mm_max_ps(_mm_sub_ps(_mm_loadu_ps(&lo_x[i]), vx), _mm_sub_ps(vx, _mm_loadu_ps(&hi_x[i]))), zero);
    const __m128 dy = _mm_max_ps(
        _mm_max_ps(_mm_sub_ps(_mm_loadu_ps(&lo_y[i]), vy), _mm_sub_ps(vy, _mm_loadu_ps(&hi_y[i]))), zero);
    const __m128 dz = _mm_max_ps(
        _mm_max_ps(_mm_sub_ps(_mm_loadu_ps(&lo_z[i]), vz), _mm_sub_ps(vz, _mm_loadu_ps(&hi_z[i]))), zero);
    const __m128 box =
        _mm_mul_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz)),
                   _mm_set1_ps(kSkipScale));
    return static_cast<unsigned>(_mm_movemask_ps(_mm_cmplt_ps(box, _mm_loadu_ps(&max[i]))));
#else
    unsigned mask = 0;
    for (std::size_t j = 0; j < 4; ++j) {
      const std::size_t b = i + j;
      const float dx = std::max(std::max(lo_x[b] - sx, sx - hi_x[b]), 0.0f);
      const float dy = std::max(std::max(lo_y[b] - sy, sy - hi_y[b]), 0.0f);
      const float dz = std::max(std::max(lo_z[b] - sz, sz - hi_z[b]), 0.0f);
      if ((dx * dx + dy * dy + dz * dz) * kSkipScale < max[b]) mask |= 1U << j;
    }
    return mask;
#endif
  }
};

// Points reordered along a Morton curve and cut into blocks of consecutive
// points, blocks into groups of consecutive blocks, each with a bounding box:
// a new sample visits only the groups, then blocks, whose box is nearer to it
// than their farthest point is to the samples so far.
class BlockedPoints {
 public:
  // Measured at 300k -> 2048 (CPU ms, tabletop / cube, a loaded 2-core machine):
  // 64x32 9.9 / 15.1, 32x64 10.0 / 13.8, 64x16 10.8 / 18.9, 128x16 11.7 / 24.2;
  // one level of 128-point blocks without groups was about 1.6x slower.
  static constexpr std::size_t kBlock = 64;  // points per block
  static constexpr std::size_t kGroup = 32;  // blocks per group

  // Takes `points`, reusing the arrays of the previous call: on the 2-core
  // test machine a fresh 10 MB of page faults cost more (~50 ms) than the sampling.
  void assign(const Eigen::Matrix3Xf& points) {
    // Morton order on a 128^3 grid over the bounding box (fine enough for blocks
    // of 64 points, and only two radix passes), sorting (key, index) pairs.
    const auto n = static_cast<std::size_t>(points.cols());
    const Eigen::Vector3f lo = points.rowwise().minCoeff();
    const Eigen::Vector3f extent = (points.rowwise().maxCoeff() - lo).cwiseMax(1e-30f);
    const Eigen::Vector3f to_grid = Eigen::Vector3f::Constant(127.0f).cwiseQuotient(extent);
    constexpr int kDigit = 11;  // 21-bit keys: two passes
    constexpr std::uint64_t kMask = (1U << kDigit) - 1;
    a.resize(n);
    b.resize(n);
    std::vector<std::uint32_t> count_low(std::size_t{1} << kDigit), count_high(std::size_t{1} << kDigit);
    const float* p = points.data();
    for (std::size_t i = 0; i < n; ++i) {
      const auto gx = static_cast<std::uint32_t>((p[3 * i] - lo.x()) * to_grid.x());
      const auto gy = static_cast<std::uint32_t>((p[3 * i + 1] - lo.y()) * to_grid.y());
      const auto gz = static_cast<std::uint32_t>((p[3 * i + 2] - lo.z()) * to_grid.z());
      const std::uint64_t key = spread_bits_10(gx) | (spread_bits_10(gy) << 1) | (spread_bits_10(gz) << 2);
      a[i] = (key << 32) | i;
      ++count_low[key & kMask];
      ++count_high[(key >> kDigit) & kMask];
    }
    std::uint32_t sum_low = 0, sum_high = 0;
    for (std::size_t d = 0; d < count_low.size(); ++d) {
      sum_low += std::exchange(count_low[d], sum_low);
      sum_high += std::exchange(count_high[d], sum_high);
    }
    for (const std::uint64_t v : a) b[count_low[(v >> 32) & kMask]++] = v;
    for (const std::uint64_t v : b) a[count_high[(v >> (32 + kDigit)) & kMask]++] = v;

    const std::size_t size = n;
    original.resize(size);
    x.resize(size);
    y.resize(size);
    z.resize(size);
    distance.assign(size, std::numeric_limits<float>::infinity());
    blocks_count_ = (size + kBlock - 1) / kBlock;
    groups_count_ = (blocks_count_ + kGroup - 1) / kGroup;
    blocks_.resize(blocks_count_, groups_count_ * kGroup);  // whole groups, padded
    groups_.resize(groups_count_);
    // Gather in sorted order, bounding each block as it fills, then each group from its blocks.
    for (std::size_t blk = 0; blk < blocks_count_; ++blk) {
      Eigen::Array3f box_lo = Eigen::Array3f::Constant(std::numeric_limits<float>::infinity());
      Eigen::Array3f box_hi = -box_lo;
      for (std::size_t k = blk * kBlock; k < std::min(size, (blk + 1) * kBlock); ++k) {
        const auto i = static_cast<std::uint32_t>(a[k]);
        const Eigen::Array3f q(p[3 * std::size_t{i}], p[3 * std::size_t{i} + 1], p[3 * std::size_t{i} + 2]);
        original[k] = i;
        x[k] = q.x();
        y[k] = q.y();
        z[k] = q.z();
        box_lo = box_lo.min(q);
        box_hi = box_hi.max(q);
      }
      set_box(blocks_, blk, box_lo, box_hi);
    }
    for (std::size_t g = 0; g < groups_count_; ++g) {
      Eigen::Array3f box_lo = Eigen::Array3f::Constant(std::numeric_limits<float>::infinity());
      Eigen::Array3f box_hi = -box_lo;
      for (std::size_t blk = g * kGroup; blk < std::min(blocks_count_, (g + 1) * kGroup); ++blk) {
        box_lo = box_lo.min(Eigen::Array3f(blocks_.lo_x[blk], blocks_.lo_y[blk], blocks_.lo_z[blk]));
        box_hi = box_hi.max(Eigen::Array3f(blocks_.hi_x[blk], blocks_.hi_y[blk], blocks_.hi_z[blk]));
      }
      set_box(groups_, g, box_lo, box_hi);
    }
  }

  [[nodiscard]] std::size_t block_count() const { return blocks_count_; }

  // Lowers every point's distance to the samples by its distance to sample
  // (sx, sy, sz). The sample's own block and group (`forced`, by block) are
  // always visited so that their max sees the sample's -1.
  void add_sample(float sx, float sy, float sz, std::size_t forced) {
    const std::size_t forced_group = forced / kGroup;
    for (std::size_t g4 = 0; g4 < groups_.max.size(); g4 += 4) {
      unsigned groups = groups_.may_change4(g4, sx, sy, sz);
      if (forced_group - g4 < 4) groups |= 1U << (forced_group - g4);
      for (; groups != 0; groups &= groups - 1) {
        const std::size_t g = g4 + static_cast<std::size_t>(std::countr_zero(groups));
        for (std::size_t b4 = g * kGroup; b4 < (g + 1) * kGroup; b4 += 4) {
          unsigned blocks = blocks_.may_change4(b4, sx, sy, sz);
          if (forced - b4 < 4) blocks |= 1U << (forced - b4);
          for (; blocks != 0; blocks &= blocks - 1) {
            const std::size_t b = b4 + static_cast<std::size_t>(std::countr_zero(blocks));
            blocks_.max[b] = update_block(b, sx, sy, sz);
          }
        }
        const auto first = blocks_.max.begin() + static_cast<std::ptrdiff_t>(g * kGroup);
        groups_.max[g] = *std::max_element(first, first + kGroup);
      }
    }
  }

  // Sorted position of the point with the largest distance, lowest original index on ties.
  [[nodiscard]] std::size_t farthest() const {
    const float best = *std::max_element(groups_.max.begin(), groups_.max.end());
    std::size_t where = 0;
    std::uint32_t lowest = std::numeric_limits<std::uint32_t>::max();
    for (std::size_t g = 0; g < groups_count_; ++g) {
      if (groups_.max[g] != best) continue;
      for (std::size_t b = g * kGroup; b < std::min(block_count(), (g + 1) * kGroup); ++b) {
        if (blocks_.max[b] != best) continue;
        for (std::size_t k = b * kBlock; k < std::min(x.size(), (b + 1) * kBlock); ++k) {
          if (distance[k] == best && original[k] < lowest) {
            lowest = original[k];
            where = k;
          }
        }
      }
    }
    return where;
  }

  std::vector<float> x, y, z;
  std::vector<float> distance;          // squared distance to the nearest sample; -1 once sampled
  std::vector<std::uint32_t> original;  // sorted position -> input index

 private:
  static void set_box(Boxes& boxes, std::size_t i, const Eigen::Array3f& lo, const Eigen::Array3f& hi) {
    boxes.lo_x[i] = lo.x();
    boxes.lo_y[i] = lo.y();
    boxes.lo_z[i] = lo.z();
    boxes.hi_x[i] = hi.x();
    boxes.hi_y[i] = hi.y();
    boxes.hi_z[i] = hi.z();
  }

  float update_block(std::size_t b, float sx, float sy, float sz) {
    const std::size_t begin = b * kBlock, end = std::min(x.size(), begin + kBlock);
    float* d = distance.data();
    const float* px = x.data();
    const float* py = y.data();
    const float* pz = z.data();
    float best = -std::numeric_limits<float>::infinity();
    std::size_t k = begin;
#if defined(__SSE2__)
    // Packed by hand: GCC 12 left a plain eight-lane loop scalar.
    // _mm_min_ps(a, b) is exactly `a < b ? a : b`, the scalar tail's rule.
    const __m128 vx = _mm_set1_ps(sx), vy = _mm_set1_ps(sy), vz = _mm_set1_ps(sz);
    __m128 vmax0 = _mm_set1_ps(best), vmax1 = vmax0;
    for (; k + 8 <= end; k += 8) {
      const __m128 dx0 = _mm_sub_ps(_mm_loadu_ps(px + k), vx), dx1 = _mm_sub_ps(_mm_loadu_ps(px + k + 4), vx);
      const __m128 dy0 = _mm_sub_ps(_mm_loadu_ps(py + k), vy), dy1 = _mm_sub_ps(_mm_loadu_ps(py + k + 4), vy);
      const __m128 dz0 = _mm_sub_ps(_mm_loadu_ps(pz + k), vz), dz1 = _mm_sub_ps(_mm_loadu_ps(pz + k + 4), vz);
      const __m128 dd0 =
          _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx0, dx0), _mm_mul_ps(dy0, dy0)), _mm_mul_ps(dz0, dz0));
      const __m128 dd1 =
          _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx1, dx1), _mm_mul_ps(dy1, dy1)), _mm_mul_ps(dz1, dz1));
      const __m128 m0 = _mm_min_ps(_mm_loadu_ps(d + k), dd0), m1 = _mm_min_ps(_mm_loadu_ps(d + k + 4), dd1);
      _mm_storeu_ps(d + k, m0);
      _mm_storeu_ps(d + k + 4, m1);
      vmax0 = _mm_max_ps(vmax0, m0);
      vmax1 = _mm_max_ps(vmax1, m1);
    }
    alignas(16) float lanes[4];
    _mm_store_ps(lanes, _mm_max_ps(vmax0, vmax1));
    best = std::max(std::max(lanes[0], lanes[1]), std::max(lanes[2], lanes[3]));
#endif
    for (; k < end; ++k) {
      const float dx = px[k] - sx, dy = py[k] - sy, dz = pz[k] - sz;
      const float dd = dx * dx + dy * dy + dz * dz;
      d[k] = d[k] < dd ? d[k] : dd;
      best = std::max(best, d[k]);
    }
    return best;
  }

  std::vector<std::uint64_t> a, b;  // (Morton key, index) and the radix sort's buffer
  Boxes blocks_, groups_;
  std::size_t blocks_count_ = 0, groups_count_ = 0;
};

}  // namespace

Eigen::Index farthest_point_first_index(Eigen::Index size, std::uint64_t seed) {
  if (size <= 0) return 0;
  return static_cast<Index>(splitmix64(seed) % static_cast<std::uint64_t>(size));
}

std::vector<Eigen::Index> farthest_point_sample(const Eigen::Matrix3Xf& points, Eigen::Index count,
                                                std::uint64_t seed) {
  const Index n = points.cols();
  if (count <= 0 || n == 0) return {};
  if (!points.allFinite())
    throw InputError("farthest_point_sample: the points hold a NaN or infinite coordinate");
  if (n > std::numeric_limits<std::uint32_t>::max() / 2)
    throw InputError("farthest_point_sample: too many points");
  std::vector<Index> out;
  if (count >= n) {
    out.resize(static_cast<std::size_t>(n));
    std::iota(out.begin(), out.end(), Index{0});
    return out;
  }
  thread_local BlockedPoints per_thread;
  BlockedPoints& blocked = per_thread;  // one TLS lookup, not one per use
  blocked.assign(points);
  out.reserve(static_cast<std::size_t>(count));
  const auto first = static_cast<std::uint32_t>(farthest_point_first_index(n, seed));
  std::size_t chosen = static_cast<std::size_t>(
      std::find(blocked.original.begin(), blocked.original.end(), first) - blocked.original.begin());
  for (Index s = 0; s < count; ++s) {
    out.push_back(blocked.original[chosen]);
    if (s + 1 == count) break;
    blocked.distance[chosen] = -1;  // never chosen again, whatever the ties
    blocked.add_sample(blocked.x[chosen], blocked.y[chosen], blocked.z[chosen],
                       chosen / BlockedPoints::kBlock);
    chosen = blocked.farthest();
  }
  return out;
}

PointCloud voxel_downsample(const PointCloud& cloud, float voxel) {
  if (!(voxel > 0) || !std::isfinite(voxel)) {
    throw InputError("voxel_downsample: the voxel size must be positive, got " + std::to_string(voxel));
  }
  const Index n = cloud.size();
  std::vector<std::uint32_t> finite;
  finite.reserve(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) {
    if (cloud.xyz.col(i).allFinite()) finite.push_back(static_cast<std::uint32_t>(i));
  }
  PointCloud out;
  if (finite.empty()) {
    out.reserve_like(cloud, 0);
    for (const auto& [name, values] : cloud.fields) out.fields.emplace_back(name, Eigen::VectorXf());
    return out;
  }
  Eigen::Vector3f lo = cloud.xyz.col(finite[0]), hi = lo;
  for (const auto i : finite) {
    lo = lo.cwiseMin(cloud.xyz.col(i));
    hi = hi.cwiseMax(cloud.xyz.col(i));
  }
  const Eigen::Vector3d dims = ((hi - lo).cast<double>() / voxel).array().floor() + 1.0;
  if (dims.prod() > 4294967295.0) {
    throw InputError("voxel_downsample: voxel " + std::to_string(voxel) +
                     " m is too small for the cloud's extent (" + std::to_string(dims.prod()) + " voxels)");
  }
  const auto nx = static_cast<std::uint32_t>(dims.x()), ny = static_cast<std::uint32_t>(dims.y());
  const float inv = 1.0f / voxel;
  std::vector<std::uint32_t> keys(finite.size());
  for (std::size_t k = 0; k < finite.size(); ++k) {
    const Eigen::Vector3f g = (cloud.xyz.col(finite[k]) - lo) * inv;
    // Clamp: rounding of (p - lo) / voxel may land one past the last cell.
    const auto ix = std::min(static_cast<std::uint32_t>(g.x()), nx - 1);
    const auto iy = std::min(static_cast<std::uint32_t>(g.y()), ny - 1);
    const auto iz = std::min(static_cast<std::uint32_t>(g.z()), static_cast<std::uint32_t>(dims.z()) - 1);
    keys[k] = ix + nx * (iy + ny * iz);
  }
  const std::vector<std::uint32_t> order = radix_order(keys);

  // Runs of equal keys are the voxels: the centroid, then the nearest point.
  std::vector<Index> representative;
  std::vector<Eigen::Vector3f> centroids;
  for (std::size_t begin = 0; begin < order.size();) {
    std::size_t end = begin;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    while (end < order.size() && keys[order[end]] == keys[order[begin]]) {
      sum += cloud.xyz.col(finite[order[end]]).cast<double>();
      ++end;
    }
    const Eigen::Vector3f centroid = (sum / static_cast<double>(end - begin)).cast<float>();
    Index nearest = finite[order[begin]];
    float nearest_d = std::numeric_limits<float>::infinity();
    for (std::size_t k = begin; k < end; ++k) {
      const Index i = finite[order[k]];
      const float d = (cloud.xyz.col(i) - centroid).squaredNorm();
      if (d < nearest_d) {
        nearest_d = d;
        nearest = i;
      }
    }
    representative.push_back(nearest);
    centroids.push_back(centroid);
    begin = end;
  }
  out = cloud.select(representative);
  for (std::size_t k = 0; k < centroids.size(); ++k) out.xyz.col(static_cast<Index>(k)) = centroids[k];
  return out;
}

}  // namespace gopla::geometry

#include "toile/mapping/region_render.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>

#include <tbb/parallel_for.h>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "toile/fast_math.hpp"
#include "toile/image/hsi.hpp"

namespace toile {
namespace {

// Four floats in one SSE register (GCC and Clang vector extension): one
// texel's (c_b, c_g, c_r, A).
using Texel = float __attribute__((vector_size(16)));

inline Texel load_texel(const float* p) {
  Texel t;
  std::memcpy(&t, p, sizeof t);
  return t;
}

// The map's footprint at (x, y) of its row: the larger of its derivatives
// along x and y, by central differences where both neighbours are mapped,
// one-sided at the edges of the mapped area. `above` and `below` are the
// neighbouring rows' pointers (null outside the map).
struct MapRow {
  const cv::Vec2f* uv;
  const float* coverage;
};

float footprint(const MapRow& row, const MapRow& above, const MapRow& below, int x, int w) {
  auto derivative = [](const cv::Vec2f* fwd, const cv::Vec2f* back, const cv::Vec2f& here) {
    if (fwd && back) return 0.5f * (*fwd - *back);
    if (fwd) return *fwd - here;
    if (back) return here - *back;
    return cv::Vec2f(1.0f, 0.0f);
  };
  const cv::Vec2f& here = row.uv[x];
  const cv::Vec2f* right = x + 1 < w && row.coverage[x + 1] > 0 ? &row.uv[x + 1] : nullptr;
  const cv::Vec2f* left = x > 0 && row.coverage[x - 1] > 0 ? &row.uv[x - 1] : nullptr;
  const cv::Vec2f* down = below.uv && below.coverage[x] > 0 ? &below.uv[x] : nullptr;
  const cv::Vec2f* up = above.uv && above.coverage[x] > 0 ? &above.uv[x] : nullptr;
  const cv::Vec2f dx = derivative(right, left, here), dy = derivative(down, up, here);
  return std::sqrt(std::max(dx.dot(dx), dy.dot(dy)));
}

std::uint8_t alpha_of(std::uint8_t mask, float coverage) {
  return static_cast<std::uint8_t>(mask * std::clamp(coverage, 0.0f, 1.0f) + 0.5f);
}

}  // namespace

RegionCache build_region_cache(const cv::Mat& mask, const SamplingMap& map,
                               const ShadingField& shading, float strength,
                               cv::Point2d fabric_origin, cv::Size image_size) {
  CV_Assert(mask.size() == map.roi.size() && shading.beta.size() == map.roi.size());
  CV_Assert((map.roi & cv::Rect(cv::Point(), image_size)) == map.roi);
  RegionCache cache;
  cache.image_size = image_size;
  cache.fabric_origin = fabric_origin;
  // Source points are stored relative to the fabric origin, so that the
  // placement's translation does not cancel large coordinates in float.
  const float ox = static_cast<float>(fabric_origin.x), oy = static_cast<float>(fabric_origin.y);
  cache.strength = strength;
  const int h = map.roi.height, w = map.roi.width;

  // Pass 1, in parallel: the runs of each row.
  std::vector<std::vector<RegionCache::Run>> row_runs(static_cast<std::size_t>(h));
  tbb::parallel_for(0, h, [&](int y) {
    const std::uint8_t* m = mask.ptr<std::uint8_t>(y);
    const float* cov = map.coverage.ptr<float>(y);
    auto& runs = row_runs[static_cast<std::size_t>(y)];
    for (int x = 0; x < w;) {
      if (alpha_of(m[x], cov[x]) == 0) {
        ++x;
        continue;
      }
      const int x0 = x;
      while (x < w && alpha_of(m[x], cov[x]) != 0) ++x;
      runs.push_back({map.roi.y + y, map.roi.x + x0, map.roi.x + x, 0});
    }
  });
  std::size_t total = 0;
  for (auto& runs : row_runs)
    for (auto& run : runs) {
      run.first = static_cast<std::uint32_t>(total);
      total += static_cast<std::size_t>(run.x1 - run.x0);
      cache.runs.push_back(run);
    }
  cache.pixels.resize(total);

  // Pass 2, in parallel: the pixels of each run.
  tbb::parallel_for(std::size_t{0}, cache.runs.size(), [&](std::size_t r) {
    const RegionCache::Run& run = cache.runs[r];
    const int y = run.y - map.roi.y;
    const std::uint8_t* m = mask.ptr<std::uint8_t>(y);
    const float* cov = map.coverage.ptr<float>(y);
    const auto* uv = map.uv.ptr<cv::Vec2f>(y);
    const float* beta = shading.beta.ptr<float>(y);
    const float* hl = shading.highlight.ptr<float>(y);
    const auto row_at = [&](int yy) {
      return yy < 0 || yy >= h ? MapRow{nullptr, nullptr}
                               : MapRow{map.uv.ptr<cv::Vec2f>(yy), map.coverage.ptr<float>(yy)};
    };
    const MapRow row = row_at(y), above = row_at(y - 1), below = row_at(y + 1);
    CachedPixel* out = cache.pixels.data() + run.first;
    std::int8_t lod = 0;
    for (int x = run.x0 - map.roi.x, i = 0; x < run.x1 - map.roi.x; ++x, ++i, ++out) {
      // The footprint changes slowly across a mesh cell: measured on every
      // fourth pixel of a run.
      if (i % 4 == 0) {
        const float rho = footprint(row, above, below, x, w);
        lod = static_cast<std::int8_t>(
            std::clamp(round_to_int(16.0f * approx_log2(std::max(rho, 1e-6f))), -128, 127));
      }
      *out = {uv[x][0] - ox,
              uv[x][1] - oy,
              beta[x],
              static_cast<std::uint16_t>(std::clamp(hl[x], 0.0f, 1.0f) * 65535.0f + 0.5f),
              alpha_of(m[x], cov[x]),
              lod};
    }
  });
  return cache;
}

namespace {

struct RenderParams {
  float a00, a01, a02, a10, a11, a12;  // source plane → level-0 texels
  int lod_offset;                      // texel scale as a mip offset, 1/16 steps
  int top_level;
  // The mip levels as tables indexed by level (the vector path gathers from
  // them): every level's texels lie in one allocation starting at `base`.
  const float* base;
  const int* level_offset;  // floats from base to the level's first texel
  const int* level_stride;  // floats per row
  const int* level_mask_x;
  const int* level_mask_y;
  const float* level_sx;
  const float* level_sy;
  float flat;  // weight of the fabric's own level A (1 − strength)
  float k;     // the fabric's constant K
  float g;     // gloss / 65535
};

// Bilinear fetch at level-0 texel coordinates (tx, ty) from one mip level.
inline Texel fetch(const RenderParams& p, int level, float tx, float ty) {
  const float fx = tx * p.level_sx[level] - 0.5f, fy = ty * p.level_sy[level] - 0.5f;
  const int xi = floor_to_int(fx), yi = floor_to_int(fy);
  const float ax = fx - static_cast<float>(xi), ay = fy - static_cast<float>(yi);
  // Power-of-two sizes make the repeat a mask (two's complement wraps
  // negative coordinates correctly).
  const int mx = p.level_mask_x[level], my = p.level_mask_y[level];
  const int x0 = xi & mx, x1 = (xi + 1) & mx;
  const float* data = p.base + p.level_offset[level];
  const std::size_t stride = static_cast<std::size_t>(p.level_stride[level]);
  const float* r0 = data + static_cast<std::size_t>(yi & my) * stride;
  const float* r1 = data + static_cast<std::size_t>((yi + 1) & my) * stride;
  const Texel t00 = load_texel(r0 + 4 * x0), t01 = load_texel(r0 + 4 * x1);
  const Texel t10 = load_texel(r1 + 4 * x0), t11 = load_texel(r1 + 4 * x1);
  const Texel top = t00 + ax * (t01 - t00);
  const Texel bottom = t10 + ax * (t11 - t10);
  return top + ay * (bottom - top);
}

// One run of pixels, one at a time: the whole inner loop of a fabric swap,
// for any x86-64 CPU, and the tail of the vector path.
void render_run(const RenderParams& p, const CachedPixel* px, int n, cv::Vec3b* out) {
  for (int i = 0; i < n; ++i, ++px) {
    const float tx = p.a00 * px->u + p.a01 * px->v + p.a02;
    const float ty = p.a10 * px->u + p.a11 * px->v + p.a12;
    // Mip-mapped filtering that blends the two levels around the footprint
    // over the middle half of each level step ("brilinear": trilinear with a
    // narrowed blend band), so no seam shows where the level changes while
    // half of the pixels need only one fetch.
    const int lod = std::max(0, px->lod + p.lod_offset);
    int level = std::min(lod >> 4, p.top_level);
    int blend = level < p.top_level ? std::clamp(((lod & 15) - 4) * 2, 0, 16) : 0;  // 1/16ths
    if (blend == 16) {
      ++level;
      blend = 0;
    }
    Texel t = fetch(p, level, tx, ty);
    if (blend != 0) {
      const Texel coarser = fetch(p, level + 1, tx, ty);
      t += (static_cast<float>(blend) * (1.0f / 16.0f)) * (coarser - t);
    }
    const float shade = p.flat * t[3] + p.k * px->beta;
    const float h = p.g * static_cast<float>(px->highlight);
    const Rgb c = clip_to_gamut_keeping_hue({t[2] * shade + h, t[1] * shade + h, t[0] * shade + h});
    cv::Vec3b& o = out[i];
    if (px->alpha == 255) {
      o = {static_cast<std::uint8_t>(c.b * 255.0f + 0.5f),
           static_cast<std::uint8_t>(c.g * 255.0f + 0.5f),
           static_cast<std::uint8_t>(c.r * 255.0f + 0.5f)};
    } else {
      const float al = px->alpha * (1.0f / 255.0f);
      o = {static_cast<std::uint8_t>(o[0] + al * (c.b * 255.0f - o[0]) + 0.5f),
           static_cast<std::uint8_t>(o[1] + al * (c.g * 255.0f - o[1]) + 0.5f),
           static_cast<std::uint8_t>(o[2] + al * (c.r * 255.0f - o[2]) + 0.5f)};
    }
  }
}

#if defined(__x86_64__)
// Bilinear fetch of all four channels at (tx, ty) on each lane's level.
__attribute__((target("avx2,fma"))) inline void fetch8(const RenderParams& p, __m256i level,
                                                       __m256 tx, __m256 ty, __m256 out4[4]) {
  const __m256 half = _mm256_set1_ps(0.5f);
  const __m256i ione = _mm256_set1_epi32(1);
  const __m256 sx = _mm256_i32gather_ps(p.level_sx, level, 4);
  const __m256 sy = _mm256_i32gather_ps(p.level_sy, level, 4);
  const __m256i mx = _mm256_i32gather_epi32(p.level_mask_x, level, 4);
  const __m256i my = _mm256_i32gather_epi32(p.level_mask_y, level, 4);
  const __m256i stride = _mm256_i32gather_epi32(p.level_stride, level, 4);
  const __m256i offset = _mm256_i32gather_epi32(p.level_offset, level, 4);
  const __m256 fx = _mm256_fmsub_ps(tx, sx, half), fy = _mm256_fmsub_ps(ty, sy, half);
  const __m256 flx = _mm256_floor_ps(fx), fly = _mm256_floor_ps(fy);
  const __m256 ax = _mm256_sub_ps(fx, flx), ay = _mm256_sub_ps(fy, fly);
  const __m256i xi = _mm256_cvttps_epi32(flx), yi = _mm256_cvttps_epi32(fly);
  const __m256i x0 = _mm256_slli_epi32(_mm256_and_si256(xi, mx), 2);
  const __m256i x1 = _mm256_slli_epi32(_mm256_and_si256(_mm256_add_epi32(xi, ione), mx), 2);
  const __m256i r0 = _mm256_add_epi32(offset, _mm256_mullo_epi32(_mm256_and_si256(yi, my), stride));
  const __m256i r1 = _mm256_add_epi32(
      offset, _mm256_mullo_epi32(_mm256_and_si256(_mm256_add_epi32(yi, ione), my), stride));
  const __m256i i00 = _mm256_add_epi32(r0, x0), i01 = _mm256_add_epi32(r0, x1);
  const __m256i i10 = _mm256_add_epi32(r1, x0), i11 = _mm256_add_epi32(r1, x1);
  for (int c = 0; c < 4; ++c) {
    const __m256i cc = _mm256_set1_epi32(c);
    const __m256 t00 = _mm256_i32gather_ps(p.base, _mm256_add_epi32(i00, cc), 4);
    const __m256 t01 = _mm256_i32gather_ps(p.base, _mm256_add_epi32(i01, cc), 4);
    const __m256 t10 = _mm256_i32gather_ps(p.base, _mm256_add_epi32(i10, cc), 4);
    const __m256 t11 = _mm256_i32gather_ps(p.base, _mm256_add_epi32(i11, cc), 4);
    const __m256 topv = _mm256_fmadd_ps(ax, _mm256_sub_ps(t01, t00), t00);
    const __m256 bottom = _mm256_fmadd_ps(ax, _mm256_sub_ps(t11, t10), t10);
    out4[c] = _mm256_fmadd_ps(ay, _mm256_sub_ps(bottom, topv), topv);
  }
}

// clip_to_gamut_keeping_hue for one channel of eight lanes.
__attribute__((target("avx2,fma"))) inline __m256 clip8(__m256 c, __m256 s, __m256 inten,
                                                        __m256 white, __m256 over) {
  const __m256 moved = _mm256_fmadd_ps(s, _mm256_sub_ps(c, inten), inten);
  return _mm256_blendv_ps(c, _mm256_blendv_ps(moved, _mm256_set1_ps(1.0f), white), over);
}

// The same loop eight pixels at a time with AVX2 and FMA: the cache's
// 16-byte pixels are transposed into lanes, texels are gathered channel by
// channel, and the results written back pixel by pixel. It computes what
// render_run() computes, up to float rounding (tests/mapping/mapper_test.cpp).
__attribute__((target("avx2,fma"))) void render_run_avx2(const RenderParams& p,
                                                         const CachedPixel* px, int n,
                                                         cv::Vec3b* out) {
  const __m256 a00 = _mm256_set1_ps(p.a00), a01 = _mm256_set1_ps(p.a01),
               a02 = _mm256_set1_ps(p.a02), a10 = _mm256_set1_ps(p.a10),
               a11 = _mm256_set1_ps(p.a11), a12 = _mm256_set1_ps(p.a12);
  const __m256 one = _mm256_set1_ps(1.0f);
  const __m256i top = _mm256_set1_epi32(p.top_level), zero = _mm256_setzero_si256();
  const __m256i ione = _mm256_set1_epi32(1), four = _mm256_set1_epi32(4),
                fifteen = _mm256_set1_epi32(15), sixteen = _mm256_set1_epi32(16);
  const __m256 flat = _mm256_set1_ps(p.flat), k = _mm256_set1_ps(p.k), g = _mm256_set1_ps(p.g);

  int i = 0;
  for (; i + 8 <= n; i += 8, px += 8) {
    // Transpose 8 × (u, v, beta, packed) into lanes ordered 0 2 4 6 1 3 5 7.
    const float* f = reinterpret_cast<const float*>(px);
    const __m256 q0 = _mm256_loadu_ps(f), q1 = _mm256_loadu_ps(f + 8), q2 = _mm256_loadu_ps(f + 16),
                 q3 = _mm256_loadu_ps(f + 24);
    const __m256 t0 = _mm256_unpacklo_ps(q0, q1), t1 = _mm256_unpackhi_ps(q0, q1);
    const __m256 t2 = _mm256_unpacklo_ps(q2, q3), t3 = _mm256_unpackhi_ps(q2, q3);
    const __m256 u = _mm256_shuffle_ps(t0, t2, 0x44), v = _mm256_shuffle_ps(t0, t2, 0xEE);
    const __m256 beta = _mm256_shuffle_ps(t1, t3, 0x44);
    const __m256i packed = _mm256_castps_si256(_mm256_shuffle_ps(t1, t3, 0xEE));
    const __m256 highlight =
        _mm256_cvtepi32_ps(_mm256_and_si256(packed, _mm256_set1_epi32(0xffff)));
    const __m256i lod_raw = _mm256_srai_epi32(packed, 24);

    const __m256 tx = _mm256_fmadd_ps(a00, u, _mm256_fmadd_ps(a01, v, a02));
    const __m256 ty = _mm256_fmadd_ps(a10, u, _mm256_fmadd_ps(a11, v, a12));
    const __m256i lod =
        _mm256_max_epi32(zero, _mm256_add_epi32(lod_raw, _mm256_set1_epi32(p.lod_offset)));
    __m256i level = _mm256_min_epi32(_mm256_srai_epi32(lod, 4), top);
    __m256i blend = _mm256_min_epi32(
        sixteen,
        _mm256_max_epi32(
            zero, _mm256_slli_epi32(_mm256_sub_epi32(_mm256_and_si256(lod, fifteen), four), 1)));
    blend = _mm256_andnot_si256(_mm256_cmpeq_epi32(level, top), blend);
    const __m256i full = _mm256_cmpeq_epi32(blend, sixteen);
    level = _mm256_sub_epi32(level, full);  // full is −1 where blend is 16
    blend = _mm256_andnot_si256(full, blend);

    __m256 t[4];
    fetch8(p, level, tx, ty, t);
    if (!_mm256_testz_si256(blend, blend)) {
      __m256 coarser[4];
      fetch8(p, _mm256_min_epi32(_mm256_add_epi32(level, ione), top), tx, ty, coarser);
      const __m256 w = _mm256_mul_ps(_mm256_cvtepi32_ps(blend), _mm256_set1_ps(1.0f / 16.0f));
      for (int c = 0; c < 4; ++c) t[c] = _mm256_fmadd_ps(w, _mm256_sub_ps(coarser[c], t[c]), t[c]);
    }
    const __m256 shade = _mm256_fmadd_ps(flat, t[3], _mm256_mul_ps(k, beta));
    const __m256 h = _mm256_mul_ps(g, highlight);
    __m256 b = _mm256_fmadd_ps(t[0], shade, h), gg = _mm256_fmadd_ps(t[1], shade, h),
           r = _mm256_fmadd_ps(t[2], shade, h);
    // clip_to_gamut_keeping_hue, lane by lane.
    const __m256 mx = _mm256_max_ps(b, _mm256_max_ps(gg, r));
    const __m256 inten =
        _mm256_mul_ps(_mm256_add_ps(b, _mm256_add_ps(gg, r)), _mm256_set1_ps(1.0f / 3.0f));
    const __m256 over = _mm256_cmp_ps(mx, one, _CMP_GT_OQ);
    if (_mm256_movemask_ps(over) != 0) {
      const __m256 s = _mm256_div_ps(_mm256_sub_ps(one, inten), _mm256_sub_ps(mx, inten));
      const __m256 white = _mm256_cmp_ps(inten, one, _CMP_GE_OQ);
      b = clip8(b, s, inten, white, over);
      gg = clip8(gg, s, inten, white, over);
      r = clip8(r, s, inten, white, over);
    }
    const __m256 scale = _mm256_set1_ps(255.0f);
    alignas(32) float ob[8], og[8], orr[8];
    _mm256_store_ps(ob, _mm256_mul_ps(b, scale));
    _mm256_store_ps(og, _mm256_mul_ps(gg, scale));
    _mm256_store_ps(orr, _mm256_mul_ps(r, scale));
    static constexpr int kLane[8] = {0, 4, 1, 5, 2, 6, 3, 7};  // pixel j is in lane kLane[j]
    for (int j = 0; j < 8; ++j) {
      const int l = kLane[j];
      cv::Vec3b& o = out[i + j];
      const std::uint8_t alpha = px[j].alpha;
      if (alpha == 255) {
        o = {static_cast<std::uint8_t>(ob[l] + 0.5f), static_cast<std::uint8_t>(og[l] + 0.5f),
             static_cast<std::uint8_t>(orr[l] + 0.5f)};
      } else {
        const float al = alpha * (1.0f / 255.0f);
        o = {static_cast<std::uint8_t>(o[0] + al * (ob[l] - o[0]) + 0.5f),
             static_cast<std::uint8_t>(o[1] + al * (og[l] - o[1]) + 0.5f),
             static_cast<std::uint8_t>(o[2] + al * (orr[l] - o[2]) + 0.5f)};
      }
    }
  }
  render_run(p, px, n - i, out + i);
}
#endif

}  // namespace

namespace {
std::atomic<bool> vector_renderer_disabled{false};
}  // namespace

void render_region(const RegionCache& cache, const FabricTexture& fabric,
                   const FabricPlacement& placement, float gloss, cv::Mat& image) {
  CV_Assert(image.type() == CV_8UC3 && !fabric.levels.empty());
  CV_Assert(cache.runs.empty() || image.size() == cache.image_size);
  // The cache's points are relative to the fabric origin already.
  const cv::Matx23d a =
      placement_transform(placement, {0, 0}, fabric.texels_per_cm_x, fabric.texels_per_cm_y);
  const float* base = fabric.storage.ptr<float>(0);
  const cv::Mat& finest = fabric.levels.front();
  std::vector<int> offset, stride, mask_x, mask_y;
  std::vector<float> sx, sy;
  for (const cv::Mat& m : fabric.levels) {
    CV_Assert(std::has_single_bit(static_cast<unsigned>(m.cols)) &&
              std::has_single_bit(static_cast<unsigned>(m.rows)));
    offset.push_back(static_cast<int>(m.ptr<float>(0) - base));
    stride.push_back(static_cast<int>(m.step1()));
    mask_x.push_back(m.cols - 1);
    mask_y.push_back(m.rows - 1);
    sx.push_back(static_cast<float>(m.cols) / static_cast<float>(finest.cols));
    sy.push_back(static_cast<float>(m.rows) / static_cast<float>(finest.rows));
  }
  // Texels per source-plane pixel, as a mip-level offset in 1/16 steps.
  const double texel_scale = std::max(std::hypot(a(0, 0), a(1, 0)), std::hypot(a(0, 1), a(1, 1)));
  const RenderParams params{static_cast<float>(a(0, 0)),
                            static_cast<float>(a(0, 1)),
                            static_cast<float>(a(0, 2)),
                            static_cast<float>(a(1, 0)),
                            static_cast<float>(a(1, 1)),
                            static_cast<float>(a(1, 2)),
                            static_cast<int>(std::lround(16.0 * std::log2(texel_scale))),
                            static_cast<int>(fabric.levels.size()) - 1,
                            base,
                            offset.data(),
                            stride.data(),
                            mask_x.data(),
                            mask_y.data(),
                            sx.data(),
                            sy.data(),
                            1.0f - cache.strength,
                            fabric.k,
                            gloss / 65535.0f};
  auto run_fn = render_run;
#if defined(__x86_64__)
  if (use_vector_renderer()) run_fn = render_run_avx2;
#endif
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cache.runs.size(), 16),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t r = range.begin(); r != range.end(); ++r) {
                        const RegionCache::Run& run = cache.runs[r];
                        run_fn(params, cache.pixels.data() + run.first, run.x1 - run.x0,
                               image.ptr<cv::Vec3b>(run.y) + run.x0);
                      }
                    });
}

bool use_vector_renderer() {
#if defined(__x86_64__)
  static const bool supported = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return supported && !vector_renderer_disabled;
#else
  return false;
#endif
}

void set_vector_renderer_enabled(bool enabled) {
  vector_renderer_disabled = !enabled;
}

}  // namespace toile

#include "romeo/core/world/view_index.h"

#include <algorithm>
#include <cmath>

namespace romeo
{
namespace
{
// rad added to each side of a body's interval: far above the rounding of the angles, far below a bin.
constexpr double kMargin = 1e-7;
const double kCosMargin = std::cos(kMargin), kSinMargin = std::sin(kMargin);
// A body's interval at most 2 (pi - 0.05) wide: its ends then lie more than two bins apart.
const double kCosWide = std::cos(0.05);
}  // namespace

ViewIndex::ViewIndex(const Eigen::Vector2d& viewpoint, double slack, const std::vector<Eigen::Vector2d>& centres,
                     const std::vector<double>& radii)
  : built_(true), viewpoint_(viewpoint), slack_(std::max(0.0, slack)), slack2_(slack_ * slack_)
{
  // Each body's bins [first, last], wrapping past the last bin; every bin when the viewpoint's slack
  // reaches into its disc. A ray from o (|o - viewpoint| <= slack) along azimuth phi meets the disc
  // (centre c, radius r, D = |c - viewpoint| > slack + r) only if phi is within asin(r / |c - o|) of the
  // direction o -> c, which is within asin(slack / D) of the direction viewpoint -> c: within
  // half = asin(r / (D - slack)) + asin(slack / D) of it. The interval's ends are that direction turned by
  // -+half, with half's sine and cosine from the two arcsines' (no trigonometric call).
  struct Span
  {
    std::uint32_t first, last;  ///< bins; first > last: wraps; first == kBins: every bin
  };
  std::vector<Span> spans(centres.size());
  for (std::size_t i = 0; i < centres.size(); ++i)
  {
    spans[i].first = kBins;
    const Eigen::Vector2d v = centres[i] - viewpoint_;
    const double d = v.norm();
    if (!(d - slack_ > radii[i] + kMargin) || !std::isfinite(d))
      continue;
    const double s1 = std::min(1.0, radii[i] / (d - slack_)), c1 = std::sqrt(std::max(0.0, 1.0 - s1 * s1));
    const double s2 = std::min(1.0, slack_ / d), c2 = std::sqrt(std::max(0.0, 1.0 - s2 * s2));
    const double sh = s1 * c2 + c1 * s2, ch = c1 * c2 - s1 * s2;
    // Widened by kMargin (a turn by it), then the ends (unnormalised: bin() reads only the direction).
    const double sw = sh * kCosMargin + ch * kSinMargin, cw = ch * kCosMargin - sh * kSinMargin;
    // Near pi the ends meet and a bin may hold both (a pseudo-angle bin spans up to 2 pi / 256 rad).
    if (!(cw > -kCosWide))
      continue;
    const double ux = v.x() / d, uy = v.y() / d;
    spans[i].first = static_cast<std::uint32_t>(bin(ux * cw + uy * sw, uy * cw - ux * sw));
    spans[i].last = static_cast<std::uint32_t>(bin(ux * cw - uy * sw, uy * cw + ux * sw));
  }
  auto each = [&](const Span& span, auto&& f) {
    if (span.first == kBins)
    {
      for (std::size_t k = 0; k < kBins; ++k)
        f(k);
    }
    else if (span.first <= span.last)
    {
      for (std::size_t k = span.first; k <= span.last; ++k)
        f(k);
    }
    else
    {
      for (std::size_t k = span.first; k < kBins; ++k)
        f(k);
      for (std::size_t k = 0; k <= span.last; ++k)
        f(k);
    }
  };
  start_.assign(kBins + 1, 0);
  for (const Span& span : spans)
    each(span, [&](std::size_t k) { ++start_[k + 1]; });
  for (std::size_t k = 1; k <= kBins; ++k)
    start_[k] += start_[k - 1];
  items_.resize(start_.back());
  // Filling moves each bin's start to the next bin's; shifted back afterwards.
  for (std::size_t i = 0; i < spans.size(); ++i)
    each(spans[i], [&](std::size_t k) { items_[start_[k]++] = static_cast<std::uint32_t>(i); });
  for (std::size_t k = kBins; k > 0; --k)
    start_[k] = start_[k - 1];
  start_[0] = 0;
}

}  // namespace romeo

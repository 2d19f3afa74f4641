#include "telenano/net/rescan_validator.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "telenano/core/error.hpp"

namespace telenano::net {

namespace {

// A window edge may lie on the scan's edge within rounding [m].
bool inside(double x0, double y0, double w, double h, double xreal, double yreal) noexcept {
  const double tol = 1e-9 * std::max(xreal, yreal);
  return w > 0.0 && h > 0.0 && x0 >= -tol && y0 >= -tol && x0 + w <= xreal + tol && y0 + h <= yreal + tol;
}

const RescanLimits& checked(const RescanLimits& l) {
  validate(l);
  return l;
}

}  // namespace

void validate(const RescanLimits& l) {
  if (!(std::isfinite(l.scan_xreal) && l.scan_xreal > 0.0))
    throw InvalidParameter("scan_xreal", l.scan_xreal, "must be > 0 m");
  if (!(std::isfinite(l.scan_yreal) && l.scan_yreal > 0.0))
    throw InvalidParameter("scan_yreal", l.scan_yreal, "must be > 0 m");
  if (l.px_min < 8 || l.px_max > 1024 || l.px_min > l.px_max)
    throw InvalidParameter("px_max", static_cast<double>(l.px_max), "must satisfy 8 <= px_min <= px_max <= 1024");
  if (!(std::isfinite(l.line_rate_max) && l.line_rate_max > 0.0))
    throw InvalidParameter("line_rate_max", l.line_rate_max, "must be > 0 Hz");
  if (!(std::isfinite(l.max_seconds) && l.max_seconds > 0.0))
    throw InvalidParameter("max_seconds", l.max_seconds, "must be > 0 s");
  if (l.queue < 1) throw InvalidParameter("queue", 0.0, "must be >= 1");
}

const char* to_string(RescanVerdict v) noexcept {
  switch (v) {
    case RescanVerdict::kDone: return "done";
    case RescanVerdict::kMalformed: return "malformed";
    case RescanVerdict::kNonFinite: return "non-finite";
    case RescanVerdict::kOutOfRange: return "out-of-range";
    case RescanVerdict::kForeign: return "foreign";
    case RescanVerdict::kStale: return "stale";
    case RescanVerdict::kBusy: return "busy";
    case RescanVerdict::kFailed: return "failed";
  }
  return "unknown";
}

std::uint32_t rescan_rows(std::uint32_t px, double width, double height) noexcept {
  // As runtime::Rescanner: at least 8 rows, the window's aspect otherwise.
  const double rows = std::round(static_cast<double>(px) * height / width);
  if (!(rows >= 8.0)) return 8;
  return rows > 1e6 ? 1000000u : static_cast<std::uint32_t>(rows);
}

double rescan_seconds(std::uint32_t px, double width, double height, double line_rate) noexcept {
  return static_cast<double>(rescan_rows(px, width, height) + 1) / line_rate;
}

RescanValidator::RescanValidator(const RescanLimits& limits) : limits_(checked(limits)) {}

RescanVerdict RescanValidator::check(const RescanRequestMessage& m, std::uint64_t followed,
                                     std::size_t waiting) noexcept {
  const RescanLimits& l = limits_;
  const RescanVerdict v = [&] {
    if (std::strncmp(m.header.frame_id, kSampleFrame, kFrameIdCapacity) != 0 || m.header.nanosec >= 1000000000u ||
        m.session == 0 || m.id == 0)
      return RescanVerdict::kMalformed;
    if (!std::isfinite(m.x0) || !std::isfinite(m.y0) || !std::isfinite(m.width) || !std::isfinite(m.height) ||
        !std::isfinite(m.line_rate))
      return RescanVerdict::kNonFinite;
    if (!inside(m.x0, m.y0, m.width, m.height, l.scan_xreal, l.scan_yreal) || m.px < l.px_min || m.px > l.px_max)
      return RescanVerdict::kOutOfRange;
    const std::uint32_t rows = rescan_rows(m.px, m.width, m.height);
    if (rows > l.px_max || !(m.line_rate > 0.0 && m.line_rate <= l.line_rate_max) ||
        !(rescan_seconds(m.px, m.width, m.height, m.line_rate) <= l.max_seconds))
      return RescanVerdict::kOutOfRange;
    if (followed != 0 && m.session != followed) return RescanVerdict::kForeign;
    if (m.session == session_ && m.id <= last_id_) return RescanVerdict::kStale;
    if (waiting >= l.queue) return RescanVerdict::kBusy;
    session_ = m.session;
    last_id_ = m.id;
    return RescanVerdict::kDone;
  }();
  counts_[static_cast<std::size_t>(v)].fetch_add(1, std::memory_order_relaxed);
  return v;
}

RescanCounts RescanValidator::counts() const noexcept {
  auto n = [&](RescanVerdict v) { return counts_[static_cast<std::size_t>(v)].load(std::memory_order_relaxed); };
  RescanCounts c;
  c.accepted = n(RescanVerdict::kDone);
  c.malformed = n(RescanVerdict::kMalformed);
  c.non_finite = n(RescanVerdict::kNonFinite);
  c.out_of_range = n(RescanVerdict::kOutOfRange);
  c.foreign = n(RescanVerdict::kForeign);
  c.stale = n(RescanVerdict::kStale);
  c.busy = n(RescanVerdict::kBusy);
  return c;
}

bool valid_rescan_image(const RescanResultMessage& m, double xreal, double yreal) noexcept {
  if (m.status != static_cast<std::uint8_t>(RescanVerdict::kDone)) return false;
  if (!std::isfinite(m.x0) || !std::isfinite(m.y0) || !std::isfinite(m.width) || !std::isfinite(m.height) ||
      !inside(m.x0, m.y0, m.width, m.height, xreal, yreal))
    return false;
  if (m.xres < 8 || m.xres > 1024 || m.yres < 8 || m.yres > 1024) return false;
  if (m.heights.size() != static_cast<std::size_t>(m.xres) * m.yres) return false;
  // NaN: no height there (the tip had lost the surface); some must be heights.
  return std::none_of(m.heights.begin(), m.heights.end(), [](float h) { return std::isinf(h); }) &&
         std::any_of(m.heights.begin(), m.heights.end(), [](float h) { return std::isfinite(h); });
}

imaging::ScanWindow rescan_window(const RescanResultMessage& m) noexcept { return {m.x0, m.y0, m.width, m.height}; }

surface::HeightMap rescan_image(const RescanResultMessage& m, std::vector<std::uint8_t>* tracked) {
  surface::HeightMap h = surface::make_height_map(m.xres, m.yres, m.width, m.height);
  h.title = "Z sensor (trace and retrace)";
  std::copy(m.heights.begin(), m.heights.end(), h.data.begin());
  // No height: the image's lowest, which adds no feature (the picture keeps its own there).
  float lowest = std::numeric_limits<float>::infinity();
  for (float v : h.data)
    if (std::isfinite(v)) lowest = std::min(lowest, v);
  if (tracked != nullptr) tracked->assign(h.data.size(), 1);
  for (std::size_t i = 0; i < h.data.size(); ++i) {
    if (std::isfinite(h.data[i])) continue;
    h.data[i] = lowest;
    if (tracked != nullptr) (*tracked)[i] = 0;
  }
  return h;
}

}  // namespace telenano::net

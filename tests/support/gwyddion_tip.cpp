#include "gwyddion_tip.hpp"

#include <stdexcept>

extern "C" {
#include <libprocess/datafield.h>
#include <libprocess/tip.h>
}

namespace telenano::test {

GwyddionTip gwyddion_estimate_tip(const surface::HeightMap& image, std::size_t tip_px, double threshold) {
  const auto nx = static_cast<gint>(image.xres), ny = static_cast<gint>(image.yres), nt = static_cast<gint>(tip_px);
  // Both store rows from the top, x along a row.
  GwyDataField* surface = gwy_data_field_new(nx, ny, image.xreal, image.yreal, FALSE);
  gdouble* s = gwy_data_field_get_data(surface);
  for (std::size_t i = 0; i < image.data.size(); ++i) s[i] = image.data[i];
  gwy_data_field_invalidate(surface);  // its cached range is that of the data written here
  GwyDataField* tip = gwy_data_field_new(nt, nt, nt * image.dx(), nt * image.dy(), TRUE);
  gint count = 0;
  GwyDataField* out = gwy_tip_estimate_full(tip, surface, threshold, FALSE, &count, nullptr, nullptr);
  if (out == nullptr) {
    g_object_unref(tip);
    g_object_unref(surface);
    throw std::runtime_error("gwy_tip_estimate_full gave no tip");
  }
  // Gwyddion's tip has its apex highest and its lowest at 0, and is the
  // reflection of ours through the apex (its dilation adds P(u) to S(x - u),
  // ours t(u) to S(x + u)); ours has its apex at 0.
  GwyddionTip r;
  r.tip = surface::make_height_map(tip_px, tip_px, nt * image.dx(), nt * image.dy());
  const gdouble* t = gwy_data_field_get_data_const(out);
  const gdouble apex = t[(nt / 2) * nt + nt / 2];
  const std::size_t n = r.tip.data.size();
  for (std::size_t i = 0; i < n; ++i) r.tip.data[i] = static_cast<surface::Sample>(t[n - 1 - i] - apex);
  r.refinements = count;
  g_object_unref(tip);  // `out` is `tip`, refined in place
  g_object_unref(surface);
  return r;
}

}  // namespace telenano::test

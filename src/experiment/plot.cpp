#include "telenano/experiment/plot.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <plplot/plplot.h>

#include "telenano/core/error.hpp"

namespace telenano::experiment {

namespace {

constexpr const char* kAxisName[3] = {"x", "y", "z"};
constexpr int kColour[3] = {1, 9, 3};  // PLplot's cmap0 red, blue, green (reset below)

void panel(const std::vector<PLFLT>& t, const std::vector<std::vector<PLFLT>>& ys, const std::vector<int>& axes,
           const char* ylabel, const char* title) {
  PLFLT lo = 0.0, hi = 0.0;
  for (const auto& y : ys)
    for (PLFLT v : y) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (hi - lo < 1e-12) hi = lo + 1.0;
  const PLFLT pad = 0.06 * (hi - lo);
  plcol0(15);
  plenv(t.front(), t.back(), lo - pad, hi + pad, 0, 2);  // axes box with a light grid
  pllab("time [s]", ylabel, title);
  for (std::size_t k = 0; k < ys.size(); ++k) {
    plcol0(kColour[axes[k]]);
    plwidth(2.0);
    plline(static_cast<PLINT>(t.size()), t.data(), ys[k].data());
  }
  // Legend: one coloured label per curve in the top-left corner.
  for (std::size_t k = 0; k < ys.size(); ++k) {
    plcol0(kColour[axes[k]]);
    plmtex("t", -1.5 - 1.2 * static_cast<PLFLT>(k), 0.02, 0.0, kAxisName[axes[k]]);
  }
  plwidth(1.0);
}

}  // namespace

void plot_force_figure(const std::vector<TraceRow>& rows, const ForcePlot& plot, const std::filesystem::path& path) {
  if (rows.size() < 2)
    throw InvalidParameter("trace", static_cast<double>(rows.size()), "needs at least 2 rows to plot");
  // PLplot ends the process when it cannot open its output: the file is
  // made here first, so that a bad path is an error, not an exit.
  if (!std::ofstream(path, std::ios::binary | std::ios::trunc)) throw FileError(path.string(), "cannot be written");
  // Decimate to at most ~4000 points per curve: more does not show at this size.
  const std::size_t stride = std::max<std::size_t>(1, rows.size() / 4000);
  std::vector<PLFLT> t;
  std::vector<std::vector<PLFLT>> master_mm(plot.master_axes.size()), force_nN(plot.force_axes.size());
  for (std::size_t i = 0; i < rows.size(); i += stride) {
    t.push_back(rows[i].t);
    for (std::size_t k = 0; k < plot.master_axes.size(); ++k)
      master_mm[k].push_back(1e3 * rows[i].p_DM[plot.master_axes[k]]);
    for (std::size_t k = 0; k < plot.force_axes.size(); ++k)
      force_nN[k].push_back(1e9 * rows[i].f_T_S[plot.force_axes[k]]);
  }

  // A fresh PLplot stream per figure, so figures never share state.
  PLINT previous = 0, stream = 0;
  plgstrm(&previous);
  plmkstrm(&stream);
  plsdev("pngcairo");
  const std::string file = path.string();
  plsfnam(file.c_str());
  const std::string geometry = std::to_string(plot.width) + "x" + std::to_string(plot.height);
  plsetopt("geometry", geometry.c_str());
  plscolbg(255, 255, 255);
  plinit();
  plscol0(15, 0, 0, 0);     // text and boxes black on white
  plscol0(1, 200, 30, 30);  // x red
  plscol0(9, 30, 60, 200);  // y blue
  plscol0(3, 20, 140, 60);  // z green
  plssub(1, 2);
  panel(t, master_mm, plot.master_axes, "master position [mm]", plot.title.c_str());
  panel(t, force_nN, plot.force_axes, "tip force [nN]", "force on the tip (> 0 repulsive)");
  plend1();
  plsstrm(previous);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec) || std::filesystem::file_size(path, ec) == 0)
    throw FileError(file, "PLplot could not write the figure (is plplot-driver-cairo installed?)");
}

}  // namespace telenano::experiment

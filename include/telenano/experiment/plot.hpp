// Figures of the experiments, drawn with PLplot (pngcairo): the master motion
// above, the tip force below, as in the paper's Figs. 8 and 9.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "telenano/experiment/trace.hpp"

namespace telenano::experiment {

struct ForcePlot {
  std::string title;                       // over the top panel
  std::vector<int> master_axes;            // axes of p_DM to draw in the top panel (0 x, 1 y, 2 z) [mm]
  std::vector<int> force_axes;             // axes of f_T_S to draw in the bottom panel [nN]
  std::size_t width = 1000, height = 750;  // [px]
};

// Writes `path` (PNG). Throws FileError when PLplot cannot write it,
// InvalidParameter for an empty trace.
void plot_force_figure(const std::vector<TraceRow>& rows, const ForcePlot& plot, const std::filesystem::path& path);

}  // namespace telenano::experiment

// A small SVG line-and-marker plot writer for the studies (no plotting dependency).
#pragma once

#include <string>
#include <vector>

namespace holzer::studies {

/// One series of a plot: points (x[i], y[i]) drawn as a line or as markers.
struct Series {
  std::string label;
  std::vector<double> x, y;
  std::string color = "#1f77b4";
  bool markers = false;  ///< small circles instead of a line
  double width = 1.5;
};

/// One panel: title, axis labels, series; x/y ranges from the data unless set (min < max).
struct Panel {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
};

/// Writes the panels stacked vertically into an SVG file; throws std::runtime_error if the
/// file cannot be written.
void WriteSvg(const std::string& path, const std::vector<Panel>& panels, int width = 900,
              int panel_height = 330);

}  // namespace holzer::studies

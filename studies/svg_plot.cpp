#include "studies/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "studies/xml_text.hpp"

namespace holzer::studies {

namespace {

/// "Nice" tick step covering span in about `target` steps (1, 2, 5 x 10^k).
double TickStep(double span, int target) {
  const double raw = span / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

}  // namespace

void WriteSvg(const std::string& path, const std::vector<Panel>& panels, int width,
              int panel_height) {
  std::ostringstream svg;
  const int height = panel_height * static_cast<int>(panels.size());
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' "
         "fill='white'/>\n";
  const double left = 80, right = 20, top = 30, bottom = 45;
  for (size_t p = 0; p < panels.size(); ++p) {
    const Panel& panel = panels[p];
    double x0 = panel.x_min, x1 = panel.x_max, y0 = panel.y_min, y1 = panel.y_max;
    if (!(x0 < x1) || !(y0 < y1)) {
      double ax = std::numeric_limits<double>::infinity(), bx = -ax, ay = ax, by = -ax;
      for (const Series& s : panel.series)
        for (size_t i = 0; i < s.x.size(); ++i) {
          ax = std::min(ax, s.x[i]), bx = std::max(bx, s.x[i]);
          ay = std::min(ay, s.y[i]), by = std::max(by, s.y[i]);
        }
      if (!(x0 < x1)) x0 = ax, x1 = bx;
      if (!(y0 < y1)) {
        const double pad = 0.05 * (by - ay + 1e-300);
        y0 = ay - pad, y1 = by + pad;
      }
    }
    const double oy = p * panel_height;
    const double w = width - left - right, h = panel_height - top - bottom;
    auto X = [&](double x) { return left + (x - x0) / (x1 - x0) * w; };
    auto Y = [&](double y) { return oy + top + (y1 - y) / (y1 - y0) * h; };
    svg << "<text x='" << width / 2 << "' y='" << oy + 18
        << "' text-anchor='middle' font-size='14'>" << EscapeXml(panel.title) << "</text>\n";
    svg << "<rect x='" << left << "' y='" << oy + top << "' width='" << w << "' height='" << h
        << "' fill='none' stroke='black'/>\n";
    const double xs = TickStep(x1 - x0, 8), ys = TickStep(y1 - y0, 6);
    for (double t = std::ceil(x0 / xs) * xs; t <= x1 + 1e-9 * xs; t += xs)
      svg << "<line x1='" << X(t) << "' y1='" << oy + top << "' x2='" << X(t) << "' y2='"
          << oy + top + h << "' stroke='#ddd'/><text x='" << X(t) << "' y='" << oy + top + h + 15
          << "' text-anchor='middle'>" << t << "</text>\n";
    for (double t = std::ceil(y0 / ys) * ys; t <= y1 + 1e-9 * ys; t += ys)
      svg << "<line x1='" << left << "' y1='" << Y(t) << "' x2='" << left + w << "' y2='" << Y(t)
          << "' stroke='#ddd'/><text x='" << left - 6 << "' y='" << Y(t) + 4
          << "' text-anchor='end'>" << (std::abs(t) < 1e-12 * ys ? 0.0 : t) << "</text>\n";
    svg << "<text x='" << left + w / 2 << "' y='" << oy + panel_height - 8
        << "' text-anchor='middle'>" << EscapeXml(panel.x_label) << "</text>\n";
    svg << "<text transform='translate(16," << oy + top + h / 2
        << ") rotate(-90)' text-anchor='middle'>" << EscapeXml(panel.y_label) << "</text>\n";
    svg << "<clipPath id='c" << p << "'><rect x='" << left << "' y='" << oy + top << "' width='"
        << w << "' height='" << h << "'/></clipPath>\n<g clip-path='url(#c" << p << ")'>\n";
    for (const Series& s : panel.series) {
      if (s.markers) {
        for (size_t i = 0; i < s.x.size(); ++i)
          svg << "<circle cx='" << X(s.x[i]) << "' cy='" << Y(s.y[i]) << "' r='1.8' fill='"
              << s.color << "'/>\n";
      } else {
        svg << "<polyline fill='none' stroke='" << s.color << "' stroke-width='" << s.width
            << "' points='";
        for (size_t i = 0; i < s.x.size(); ++i) svg << X(s.x[i]) << ',' << Y(s.y[i]) << ' ';
        svg << "'/>\n";
      }
    }
    svg << "</g>\n";
    for (size_t k = 0; k < panel.series.size(); ++k) {
      const double lx = left + w - 300, ly = oy + top + 16 + 16 * k;
      svg << "<rect x='" << lx << "' y='" << ly - 9 << "' width='14' height='3' fill='"
          << panel.series[k].color << "'/><text x='" << lx + 20 << "' y='" << ly << "'>"
          << EscapeXml(panel.series[k].label) << "</text>\n";
    }
  }
  svg << "</svg>\n";
  std::ofstream file(path);
  if (!file) throw std::runtime_error("cannot write " + path);
  file << svg.str();
  if (!file) throw std::runtime_error("cannot write " + path);
}

}  // namespace holzer::studies

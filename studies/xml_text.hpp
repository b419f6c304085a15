// Text for SVG and HTML documents (studies/svg_plot.cpp, studies/sensitivity_report.cpp).
#pragma once

#include <string>

namespace holzer {

/// text with &, < and > escaped.
inline std::string EscapeXml(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

}  // namespace holzer

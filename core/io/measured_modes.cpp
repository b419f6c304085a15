#include "core/io/measured_modes.hpp"

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

#include "core/io/model_file.hpp"
#include "core/network/mode_correlation.hpp"
#include "core/network/network.hpp"

namespace holzer {

namespace {

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::stringstream in(line);
  while (std::getline(in, cell, ',')) {
    const size_t a = cell.find_first_not_of(" \t\r"), b = cell.find_last_not_of(" \t\r");
    cells.push_back(a == std::string::npos ? std::string() : cell.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

}  // namespace

MeasuredModes ParseMeasuredModesCsv(const std::string& text, const std::string& source) {
  MeasuredModes out;
  out.source = source;
  std::stringstream in(text);
  std::string line;
  int number = 0;
  bool header = false;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos ||
        line[line.find_first_not_of(" \t")] == '#')
      continue;
    const std::vector<std::string> cells = SplitCells(line);
    if (!header) {
      if (cells.empty() || cells[0] != "hz")
        throw ModelFileError(source, number, 1, "hz",
                             "expected the header 'hz,NODE.DOF,...' (first column hz)");
      for (size_t c = 1; c < cells.size(); ++c) {
        const size_t dot = cells[c].rfind('.');
        if (dot == std::string::npos || dot == 0 || NodeDofIndex(cells[c].substr(dot + 1)) < 0)
          throw ModelFileError(source, number, static_cast<int>(c) + 1, cells[c],
                               "expected a sensor NODE.DOF with DOF one of ux, uy, uz, rx, ry, "
                               "rz");
        out.sensors.push_back(cells[c]);
      }
      if (out.sensors.empty())
        throw ModelFileError(source, number, 2, "", "expected at least one sensor column");
      header = true;
      continue;
    }
    if (cells.size() != out.sensors.size() + 1)
      throw ModelFileError(source, number, 1, "",
                           "expected " + std::to_string(out.sensors.size() + 1) +
                               " cells (hz and one per sensor), got " +
                               std::to_string(cells.size()));
    std::vector<double> row;
    for (size_t c = 0; c < cells.size(); ++c) {
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || *end != '\0' || !std::isfinite(v) || (c == 0 && !(v > 0.0)))
        throw ModelFileError(source, number, static_cast<int>(c) + 1,
                             c == 0 ? std::string("hz") : out.sensors[c - 1],
                             c == 0 ? "expected a frequency in Hz > 0, got '" + cells[c] + "'"
                                    : "expected a finite number, got '" + cells[c] + "'");
      row.push_back(v);
    }
    rows.push_back(row);
  }
  if (!header) throw ModelFileError(source, number, 1, "", "expected a header line 'hz,...'");
  if (rows.empty()) throw ModelFileError(source, number, 1, "", "expected at least one mode row");
  out.shapes.resize(static_cast<Eigen::Index>(out.sensors.size()),
                    static_cast<Eigen::Index>(rows.size()));
  for (size_t m = 0; m < rows.size(); ++m) {
    out.hz.push_back(rows[m][0]);
    for (size_t k = 0; k < out.sensors.size(); ++k) out.shapes(k, m) = rows[m][k + 1];
  }
  return out;
}

MeasuredModes ReadMeasuredModesCsv(const std::string& path) {
  return ParseMeasuredModesCsv(ReadModelText(path), path);
}

void MatchTestNodes(const Network<double>& net, MeasuredModes* test) {
  std::map<std::string, std::string> model_node;  // test node -> model node
  if (!test->node_positions.empty()) {
    const double extent = NetworkExtent(net), tolerance = 0.01 * extent;
    std::map<int, std::string> taken;
    double worst = 0.0;
    std::string worst_node;
    for (const auto& [name, x] : test->node_positions) {
      int best = -1;
      double distance = std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < net.nodes.size(); ++i) {
        const double d = (net.nodes[i].x - x).norm();
        if (d < distance) distance = d, best = static_cast<int>(i);
      }
      if (best < 0 || !(distance <= tolerance)) continue;  // a test node no sensor may use
      if (taken.count(best))
        throw std::invalid_argument(test->source + ": test nodes " + taken[best] + " and " + name +
                                    " are both nearest to the model's node '" +
                                    net.nodes[best].name + "'");
      taken[best] = name;
      model_node[name] = net.nodes[best].name;
      if (distance >= worst) worst = distance, worst_node = name;
    }
    std::ostringstream note;
    note << std::setprecision(3) << model_node.size()
         << " test nodes matched to the model's nearest nodes by their coordinates; largest "
            "distance "
         << worst << " (test node " << worst_node << "), tolerance " << tolerance
         << " (1 % of the extent)";
    test->notes.push_back(note.str());
  }
  for (std::string& sensor : test->sensors) {
    const size_t dot = sensor.rfind('.');
    const std::string node = sensor.substr(0, dot), dof = sensor.substr(dot + 1);
    if (test->node_positions.empty()) {
      if (net.FindNode(node) < 0)
        throw std::invalid_argument(test->source + ": sensor " + sensor +
                                    ": the model has no node '" + node + "'");
      continue;
    }
    const auto it = model_node.find(node);
    if (it == model_node.end())
      throw std::invalid_argument(
          test->source + ": sensor " + sensor + ": test node " + node +
          (test->node_positions.count(node)
               ? " is farther than 1 % of the extent from every node of the model"
               : " has no coordinates (datasets 15 / 2411)"));
    sensor = it->second + "." + dof;
  }
}

}  // namespace holzer

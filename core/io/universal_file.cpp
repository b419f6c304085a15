#include "core/io/universal_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "core/io/model_file.hpp"

namespace holzer {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

/// One dataset: its number, the line of its first record and its records (the lines between
/// the number and the closing "-1").
struct Dataset {
  int number = 0;
  int line = 0;  ///< of the first record (1-based)
  std::vector<std::string> records;
};

/// Reads the records of a dataset as a cursor: fields by whitespace (Fortran D exponents
/// read as E), errors naming the dataset, record and line.
class Records {
 public:
  Records(const Dataset& d, const std::string& source) : d_(d), source_(source) {}

  int line() const { return d_.line + static_cast<int>(next_); }
  bool done() const { return next_ >= d_.records.size(); }
  /// The next record, raw.
  const std::string& Raw(const std::string& what) {
    if (done()) Fail(what, "expected " + what + ", got the end of the dataset");
    return d_.records[next_++];
  }
  /// The next record's whitespace fields, at least `count`.
  std::vector<std::string> Fields(const std::string& what, size_t count) {
    const int at = line();
    std::istringstream in(Raw(what));
    std::vector<std::string> out;
    for (std::string f; in >> f;) out.push_back(f);
    if (out.size() < count)
      throw ModelFileError(source_, at, 1, Key(),
                           "expected " + what + " (" + std::to_string(count) + " fields), got " +
                               std::to_string(out.size()));
    return out;
  }
  double Number(const std::string& text, const std::string& what, int at) const {
    std::string t = text;
    std::replace(t.begin(), t.end(), 'D', 'E');
    std::replace(t.begin(), t.end(), 'd', 'e');
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0' || !std::isfinite(v))
      throw ModelFileError(source_, at, 1, Key(),
                           "expected " + what + " (a finite number), got '" + text + "'");
    return v;
  }
  int Integer(const std::string& text, const std::string& what, int at) const {
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || v < std::numeric_limits<int>::min() ||
        v > std::numeric_limits<int>::max())
      throw ModelFileError(source_, at, 1, Key(),
                           "expected " + what + " (an integer), got '" + text + "'");
    return static_cast<int>(v);
  }
  /// Every remaining field as numbers (the data block), with the line of each.
  std::vector<double> Rest(const std::string& what) {
    std::vector<double> out;
    while (!done()) {
      const int at = line();
      std::istringstream in(d_.records[next_++]);
      for (std::string f; in >> f;) out.push_back(Number(f, what, at));
    }
    return out;
  }
  [[noreturn]] void Fail(const std::string&, const std::string& detail) const {
    throw ModelFileError(source_, line(), 1, Key(), detail);
  }
  std::string Key() const { return "dataset " + std::to_string(d_.number); }

 private:
  const Dataset& d_;
  const std::string& source_;
  size_t next_ = 0;
};

std::vector<Dataset> SplitDatasets(const std::string& text, const std::string& source,
                                   std::vector<std::string>* skipped) {
  std::vector<Dataset> out;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  enum { kOutside, kNumber, kInside } state = kOutside;
  Dataset current;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = Trim(line);
    if (state == kOutside) {
      if (t.empty()) continue;
      if (t != "-1")
        throw ModelFileError(source, number, 1, "",
                             "expected '-1', the start of a dataset, got '" + t + "'");
      state = kNumber;
    } else if (state == kNumber) {
      std::istringstream fields(t);
      std::string first;
      fields >> first;
      if (!first.empty() && (first.back() == 'b' || first.back() == 'B'))
        throw ModelFileError(source, number, 1, "dataset " + first,
                             "expected an ASCII dataset, got a binary one (" + first +
                                 "): export the file as ASCII");
      char* end = nullptr;
      const long n = std::strtol(first.c_str(), &end, 10);
      if (first.empty() || *end != '\0' || n <= 0)
        throw ModelFileError(source, number, 1, "",
                             "expected a dataset number after '-1', got '" + t + "'");
      current = Dataset{static_cast<int>(n), number + 1, {}};
      state = kInside;
    } else if (t == "-1") {
      if (current.number == 15 || current.number == 2411 || current.number == 55 ||
          current.number == 58)
        out.push_back(current);
      else
        skipped->push_back("dataset " + std::to_string(current.number) + " at line " +
                           std::to_string(current.line - 1));
      state = kOutside;
    } else {
      current.records.push_back(line);
    }
  }
  if (state != kOutside)
    throw ModelFileError(source, number, 1,
                         state == kInside ? "dataset " + std::to_string(current.number) : "",
                         "expected the dataset to end with a line '-1', got the end of the file");
  return out;
}

void ReadNodes15(const Dataset& d, const std::string& source, UniversalFile* file) {
  Records r(d, source);
  while (!r.done()) {
    const int at = r.line();
    const std::vector<std::string> f = r.Fields("a node: label, 3 systems, x, y, z", 7);
    file->nodes[r.Integer(f[0], "a node label", at)] =
        Eigen::Vector3d(r.Number(f[4], "x", at), r.Number(f[5], "y", at), r.Number(f[6], "z", at));
  }
}

void ReadNodes2411(const Dataset& d, const std::string& source, UniversalFile* file) {
  Records r(d, source);
  while (!r.done()) {
    const int at = r.line();
    const int label =
        r.Integer(r.Fields("record 1: label, systems, color", 4)[0], "a node label", at);
    const int at2 = r.line();
    const std::vector<std::string> x = r.Fields("record 2: the node's x, y, z", 3);
    file->nodes[label] = Eigen::Vector3d(r.Number(x[0], "x", at2), r.Number(x[1], "y", at2),
                                         r.Number(x[2], "z", at2));
  }
}

void ReadShape55(const Dataset& d, const std::string& source, UniversalFile* file) {
  Records r(d, source);
  for (int id = 0; id < 5; ++id) r.Raw("ID line " + std::to_string(id + 1));
  UniversalShape shape;
  shape.line = d.line;
  int at = r.line();
  const std::vector<std::string> r6 = r.Fields(
      "record 6: model type, analysis type, data characteristic, specific data type, data type, "
      "values per node",
      6);
  const int analysis = r.Integer(r6[1], "the analysis type", at);
  const int data_type = r.Integer(r6[4], "the data type", at);
  shape.per_node = r.Integer(r6[5], "the values per node", at);
  if (analysis != 2 && analysis != 3 && analysis != 7)
    throw ModelFileError(source, at, 1, r.Key(),
                         "expected a mode shape (analysis type 2 normal mode, 3 or 7 complex "
                         "mode), got analysis type " +
                             std::to_string(analysis));
  if (data_type != 2 && data_type != 4 && data_type != 5 && data_type != 6)
    throw ModelFileError(
        source, at, 1, r.Key(),
        "expected data type 2 or 4 (real) or 5 or 6 (complex), got " + std::to_string(data_type));
  if (shape.per_node != 3 && shape.per_node != 6)
    throw ModelFileError(source, at, 1, r.Key(),
                         "expected 3 or 6 values per node, got " + std::to_string(shape.per_node));
  at = r.line();
  const std::vector<std::string> r7 = r.Fields("record 7: integer parameters", 4);
  shape.mode = r.Integer(r7[3], "the mode number", at);
  at = r.line();
  const std::vector<std::string> r8 = r.Fields("record 8: real parameters", analysis == 2 ? 1 : 2);
  if (analysis == 2) {
    shape.hz = r.Number(r8[0], "the frequency (Hz)", at);
    if (r8.size() > 2) shape.damping = r.Number(r8[2], "the viscous damping ratio", at);
  } else {
    const std::complex<double> s(r.Number(r8[0], "Re of the eigenvalue", at),
                                 r.Number(r8[1], "Im of the eigenvalue", at));
    shape.hz = std::abs(s.imag()) / (2.0 * M_PI);
    shape.damping = std::abs(s) > 0.0 ? -s.real() / std::abs(s) : 0.0;
  }
  if (!(shape.hz > 0.0))
    throw ModelFileError(source, at, 1, r.Key(),
                         "expected a mode frequency > 0, got " + std::to_string(shape.hz));
  const bool complex = data_type >= 5;
  const size_t width = 1 + shape.per_node * (complex ? 2 : 1);
  at = r.line();
  const std::vector<double> values = r.Rest("node data");
  if (values.empty() || values.size() % width != 0)
    throw ModelFileError(source, at, 1, r.Key(),
                         "expected per node its label and " + std::to_string(width - 1) +
                             " values, got " + std::to_string(values.size()) + " numbers in all");
  const int n = static_cast<int>(values.size() / width);
  shape.values.resize(n, shape.per_node);
  for (int i = 0; i < n; ++i) {
    const double label = values[i * width];
    if (label != std::floor(label))
      throw ModelFileError(source, at, 1, r.Key(),
                           "expected an integer node label, got " + std::to_string(label));
    shape.nodes.push_back(static_cast<int>(label));
    for (int c = 0; c < shape.per_node; ++c)
      shape.values(i, c) = complex ? std::complex<double>(values[i * width + 1 + 2 * c],
                                                          values[i * width + 2 + 2 * c])
                                   : std::complex<double>(values[i * width + 1 + c], 0.0);
  }
  file->shapes.push_back(shape);
}

void ReadFunction58(const Dataset& d, const std::string& source, UniversalFile* file) {
  Records r(d, source);
  for (int id = 0; id < 5; ++id) r.Raw("ID line " + std::to_string(id + 1));
  UniversalFunction f;
  f.line = d.line;
  int at = r.line();
  const std::string r6 = r.Raw("record 6");
  std::vector<std::string> fields;
  {
    std::istringstream in(r6);
    for (std::string x; in >> x;) fields.push_back(x);
  }
  if (fields.size() != 10) {  // entity names with blanks: the fixed columns
    const int widths[10] = {5, 10, 5, 10, 11, 10, 4, 11, 10, 4};
    fields.clear();
    size_t p = 0;
    for (int w : widths) {
      fields.push_back(p < r6.size() ? Trim(r6.substr(p, w)) : std::string());
      p += w;
    }
  }
  f.function_type = r.Integer(fields[0], "record 6: the function type", at);
  f.response_node = r.Integer(fields[5], "record 6: the response node", at);
  f.response_direction = r.Integer(fields[6], "record 6: the response direction", at);
  f.reference_node = r.Integer(fields[8], "record 6: the reference node", at);
  f.reference_direction = r.Integer(fields[9], "record 6: the reference direction", at);
  for (int dir : {f.response_direction, f.reference_direction})
    if (dir == 0 || std::abs(dir) > 6)
      throw ModelFileError(
          source, at, 1, r.Key(),
          "expected directions +-1..6 (X, Y, Z, RX, RY, RZ), got " + std::to_string(dir));
  at = r.line();
  const std::vector<std::string> r7 = r.Fields(
      "record 7: ordinate data type, points, spacing, abscissa minimum, increment, z value", 6);
  const int ordinate = r.Integer(r7[0], "the ordinate data type", at);
  const int points = r.Integer(r7[1], "the number of points", at);
  const int even = r.Integer(r7[2], "the abscissa spacing", at);
  const double x0 = r.Number(r7[3], "the abscissa minimum", at);
  const double dx = r.Number(r7[4], "the abscissa increment", at);
  if (ordinate != 2 && ordinate != 4 && ordinate != 5 && ordinate != 6)
    throw ModelFileError(source, at, 1, r.Key(),
                         "expected ordinate data type 2 or 4 (real), 5 or 6 (complex), got " +
                             std::to_string(ordinate));
  if (points < 3)
    throw ModelFileError(source, at, 1, r.Key(),
                         "expected at least 3 points, got " + std::to_string(points));
  if (even != 0 && even != 1)
    throw ModelFileError(
        source, at, 1, r.Key(),
        "expected abscissa spacing 0 (uneven) or 1 (even), got " + std::to_string(even));
  if (even == 1 && !(dx > 0.0))
    throw ModelFileError(source, at, 1, r.Key(),
                         "expected an abscissa increment > 0, got " + r7[4]);
  r.Raw("record 8 (abscissa data characteristics)");
  at = r.line();
  const std::vector<std::string> r9 = r.Fields("record 9 (ordinate data characteristics)", 1);
  f.ordinate_type = r.Integer(r9[0], "the ordinate's specific data type", at);
  r.Raw("record 10 (ordinate denominator data characteristics)");
  r.Raw("record 11 (z-axis data characteristics)");
  at = r.line();
  const std::vector<double> values = r.Rest("function data");
  const bool complex = ordinate >= 5;
  const size_t width = (complex ? 2 : 1) + (even ? 0 : 1);
  if (values.size() != width * static_cast<size_t>(points))
    throw ModelFileError(source, at, 1, r.Key(),
                         "expected " + std::to_string(points) + " points of " +
                             std::to_string(width) + " numbers, got " +
                             std::to_string(values.size()) + " numbers");
  f.hz.resize(points);
  f.values.resize(points);
  for (int i = 0; i < points; ++i) {
    const double* v = values.data() + i * width;
    f.hz(i) = even ? x0 + i * dx : v[0];
    const double* y = even ? v : v + 1;
    f.values(i) = std::complex<double>(y[0], complex ? y[1] : 0.0);
    if (i > 0 && !(f.hz(i) > f.hz(i - 1)))
      throw ModelFileError(source, at, 1, r.Key(), "expected increasing abscissae");
  }
  file->functions.push_back(f);
}

const char* const kDirectionNames[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};

std::string SensorName(int node, int direction) {
  return std::to_string(node) + "." + kDirectionNames[std::abs(direction) - 1];
}

void AddNodePositions(const UniversalFile& file, MeasuredModes* out) {
  for (const auto& [label, x] : file.nodes) out->node_positions[std::to_string(label)] = x;
  for (const std::string& s : file.skipped) out->notes.push_back(s + " skipped (not read)");
}

/// The receptance equivalent of an FRF value at hz: velocity / (i omega), acceleration /
/// (-omega^2), displacement (or an unknown ordinate) as it is.
std::complex<double> Receptance(const UniversalFunction& f, double hz,
                                const std::complex<double>& h) {
  const double omega = 2.0 * M_PI * hz;
  if (f.ordinate_type == 11) return h / std::complex<double>(0.0, omega);
  if (f.ordinate_type == 12) return -h / (omega * omega);
  return h;
}

}  // namespace

bool LooksLikeUniversalFile(const std::string& text) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const std::string t = Trim(line);
    if (!t.empty()) return t == "-1";
  }
  return false;
}

UniversalFile ParseUniversalFile(const std::string& text, const std::string& source) {
  UniversalFile file;
  file.source = source;
  for (const Dataset& d : SplitDatasets(text, source, &file.skipped)) {
    if (d.number == 15) ReadNodes15(d, source, &file);
    if (d.number == 2411) ReadNodes2411(d, source, &file);
    if (d.number == 55) ReadShape55(d, source, &file);
    if (d.number == 58) ReadFunction58(d, source, &file);
  }
  return file;
}

MeasuredModes IdentifyModesFromFrfs(const UniversalFile& file, const PeakPickingOptions& options) {
  MeasuredModes out;
  out.source = file.source;
  AddNodePositions(file, &out);
  std::map<std::pair<int, int>, int> per_reference;
  for (const UniversalFunction& f : file.functions)
    if (f.function_type == 4) ++per_reference[{f.reference_node, f.reference_direction}];
  if (per_reference.empty())
    throw ModelFileError(file.source, 0, 0, "",
                         "expected mode shapes (dataset 55) or frequency response functions "
                         "(dataset 58, function type 4), got neither");
  const auto reference =
      std::max_element(per_reference.begin(), per_reference.end(),
                       [](const auto& a, const auto& b) { return a.second < b.second; })
          ->first;
  std::vector<const UniversalFunction*> frfs;
  std::map<std::string, int> seen;
  for (const UniversalFunction& f : file.functions) {
    if (f.function_type != 4) continue;
    if (std::make_pair(f.reference_node, f.reference_direction) != reference) continue;
    const std::string name = SensorName(f.response_node, f.response_direction);
    if (seen.count(name))
      throw ModelFileError(file.source, f.line, 1, "dataset 58",
                           "expected each response DOF once per reference, got " + name +
                               " again (first at line " + std::to_string(seen[name]) + ")");
    seen[name] = f.line;
    if (!frfs.empty() &&
        (f.hz.size() != frfs[0]->hz.size() ||
         !((f.hz - frfs[0]->hz).cwiseAbs().maxCoeff() <= 1e-9 * frfs[0]->hz.cwiseAbs().maxCoeff())))
      throw ModelFileError(file.source, f.line, 1, "dataset 58",
                           "expected every FRF on the abscissa of the first (line " +
                               std::to_string(frfs[0]->line) + ")");
    frfs.push_back(&f);
    out.sensors.push_back(name);
  }
  out.notes.push_back(std::to_string(frfs.size()) + " FRFs of reference " +
                      SensorName(reference.first, reference.second) +
                      ": modes identified by peak picking (mode indicator, quadrature picking)");
  for (const auto& [ref, count] : per_reference)
    if (ref != reference)
      out.notes.push_back(std::to_string(count) + " FRFs of reference " +
                          SensorName(ref.first, ref.second) + " not used");
  const Eigen::VectorXd& hz = frfs[0]->hz;
  const int n = static_cast<int>(hz.size());
  Eigen::VectorXd indicator = Eigen::VectorXd::Zero(n);
  for (const UniversalFunction* f : frfs) {
    const double peak = f->values.cwiseAbs2().maxCoeff();
    if (peak > 0.0) indicator += f->values.cwiseAbs2() / peak;
  }
  const double top = indicator.maxCoeff();
  std::vector<double> modes_hz, damping;
  std::vector<Eigen::VectorXd> shapes;
  for (int i = 1; i + 1 < n; ++i) {
    const double v = indicator(i);
    if (!(v > indicator(i - 1) && v >= indicator(i + 1)) || !(v >= options.floor * top)) continue;
    // The saddles: the lowest indicator between the peak and the next higher value each side.
    int left = i, right = i;
    double left_min = v, right_min = v;
    while (left > 0 && indicator(left - 1) <= v) left_min = std::min(left_min, indicator(--left));
    while (right + 1 < n && indicator(right + 1) <= v)
      right_min = std::min(right_min, indicator(++right));
    const bool left_open = left == 0, right_open = right == n - 1;  // no higher value that side
    const double saddle = left_open && right_open ? std::min(left_min, right_min)
                          : left_open             ? right_min
                          : right_open            ? left_min
                                                  : std::max(left_min, right_min);
    if (!(v >= options.prominence * saddle)) continue;
    // Parabola through log I at i - 1, i, i + 1 (uneven bins: its vertex in the local spacing).
    const double a = std::log(indicator(i - 1)), b = std::log(v), c = std::log(indicator(i + 1));
    const double curvature = a - 2.0 * b + c;
    double delta = curvature < 0.0 ? 0.5 * (a - c) / curvature : 0.0;
    delta = std::clamp(delta, -0.5, 0.5);
    const double step = delta >= 0.0 ? hz(i + 1) - hz(i) : hz(i) - hz(i - 1);
    const double f0 = hz(i) + delta * step;
    // Half-power points of I inside the saddles.
    const auto crossing = [&](int from, int direction, int stop) {
      for (int k = from; k != stop; k += direction) {
        const int k2 = k + direction;
        if (indicator(k2) <= 0.5 * v) {
          const double t = (indicator(k) - 0.5 * v) / (indicator(k) - indicator(k2));
          return hz(k) + t * (hz(k2) - hz(k));
        }
      }
      return kNaN;
    };
    const double f1 = crossing(i, -1, left), f2 = crossing(i, +1, right);
    damping.push_back((f2 - f1) / (2.0 * f0));
    modes_hz.push_back(f0);
    // Quadrature picking at f0, linear between the bins around it.
    const int k0 = delta >= 0.0 ? i : i - 1;
    const double t = (f0 - hz(k0)) / (hz(k0 + 1) - hz(k0));
    Eigen::VectorXd shape(frfs.size());
    for (size_t j = 0; j < frfs.size(); ++j) {
      const UniversalFunction& f = *frfs[j];
      const double q = (1.0 - t) * Receptance(f, hz(k0), f.values(k0)).imag() +
                       t * Receptance(f, hz(k0 + 1), f.values(k0 + 1)).imag();
      shape(j) = (f.response_direction < 0) != (f.reference_direction < 0) ? -q : q;
    }
    shapes.push_back(shape);
  }
  if (modes_hz.empty())
    throw ModelFileError(file.source, frfs[0]->line, 1, "dataset 58",
                         "expected at least one resonance peak in the FRFs, found none");
  out.hz = modes_hz;
  out.damping = damping;
  out.shapes.resize(static_cast<Eigen::Index>(out.sensors.size()),
                    static_cast<Eigen::Index>(shapes.size()));
  for (size_t m = 0; m < shapes.size(); ++m) out.shapes.col(m) = shapes[m];
  return out;
}

MeasuredModes UniversalMeasuredModes(const UniversalFile& file) {
  if (file.shapes.empty()) return IdentifyModesFromFrfs(file);
  MeasuredModes out;
  out.source = file.source;
  AddNodePositions(file, &out);
  // The sensors: every node and component of the first shape; every shape gives the same.
  const UniversalShape& first = file.shapes[0];
  for (int node : first.nodes)
    for (int c = 0; c < first.per_node; ++c) out.sensors.push_back(SensorName(node, c + 1));
  out.shapes.resize(static_cast<Eigen::Index>(out.sensors.size()),
                    static_cast<Eigen::Index>(file.shapes.size()));
  for (size_t m = 0; m < file.shapes.size(); ++m) {
    const UniversalShape& s = file.shapes[m];
    if (s.nodes != first.nodes || s.per_node != first.per_node)
      throw ModelFileError(file.source, s.line, 1, "dataset 55",
                           "expected every mode shape at the nodes and components of the first "
                           "(line " +
                               std::to_string(first.line) + "), got others");
    // A complex shape turned so that its largest component is real (its real part then
    // carries the mode: a normal mode's phase is 0 or pi everywhere).
    std::complex<double> big = 0.0;
    for (Eigen::Index k = 0; k < s.values.size(); ++k)
      if (std::abs(s.values(k)) > std::abs(big)) big = s.values(k);
    const std::complex<double> turn = std::abs(big) > 0.0 ? std::conj(big) / std::abs(big) : 1.0;
    for (size_t i = 0; i < s.nodes.size(); ++i)
      for (int c = 0; c < s.per_node; ++c)
        out.shapes(static_cast<Eigen::Index>(i) * s.per_node + c, m) =
            (turn * s.values(i, c)).real();
    out.hz.push_back(s.hz);
    out.damping.push_back(s.damping > 0.0 ? s.damping : kNaN);
  }
  return out;
}

MeasuredModes ReadMeasuredModesUniversal(const std::string& path) {
  return UniversalMeasuredModes(ParseUniversalFile(ReadModelText(path), path));
}

MeasuredModes ReadMeasuredModes(const std::string& path) {
  const std::string text = ReadModelText(path);
  return LooksLikeUniversalFile(text) ? UniversalMeasuredModes(ParseUniversalFile(text, path))
                                      : ParseMeasuredModesCsv(text, path);
}

}  // namespace holzer

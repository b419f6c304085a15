// Test data in the Universal File Format (ASCII, as modal test systems export it): node
// coordinates (datasets 15 and 2411), mode shapes at nodes (55: normal modes, analysis type 2,
// and complex modes, 3 and 7) and functions at nodal DOFs (58: frequency response functions,
// function type 4). The sensitivity report's test-correlation input beside the CSV of
// measured_modes.hpp: the measured modes are the 55 shapes when the file has any, else they
// are identified from the 58 FRFs by peak picking (IdentifyModesFromFrfs).
//
// A dataset is the lines between a line "-1" and the next; the line after the first names the
// dataset (a trailing "b", a binary 58b, is refused with a message). Other datasets (151, 164,
// ...) are skipped and named in MeasuredModes::notes.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <map>
#include <string>
#include <vector>

#include "core/io/measured_modes.hpp"

namespace holzer {

/// One dataset 55 (data at nodes) of a mode: its frequency (Hz; a complex mode's |Im s| / 2 pi,
/// its damping ratio -Re s / |s|) and per node the three or six values (ux, uy, uz[, rx, ry,
/// rz], global axes), complex (real data have zero imaginary parts).
struct UniversalShape {
  int line = 0;  ///< of the dataset's first record
  int mode = 0;
  double hz = 0.0;
  double damping = 0.0;  ///< viscous damping ratio as given (0 when not)
  int per_node = 3;
  std::vector<int> nodes;
  Eigen::MatrixXcd values;  ///< nodes x per_node
};

/// One dataset 58 (function at a nodal DOF): the response and reference node labels and
/// directions (1..6 = +X, +Y, +Z, +RX, +RY, +RZ; negative: along minus that axis), the
/// ordinate's specific data type (8 displacement, 11 velocity, 12 acceleration; 0 unknown), the
/// abscissa (Hz) and the complex ordinate (real data: zero imaginary parts).
struct UniversalFunction {
  int line = 0;
  int function_type = 0;  ///< 4: frequency response function
  int response_node = 0, response_direction = 0;
  int reference_node = 0, reference_direction = 0;
  int ordinate_type = 0;
  Eigen::VectorXd hz;
  Eigen::VectorXcd values;
};

struct UniversalFile {
  std::string source;
  std::map<int, Eigen::Vector3d> nodes;  ///< label -> coordinates (15, 2411)
  std::vector<UniversalShape> shapes;
  std::vector<UniversalFunction> functions;
  std::vector<std::string> skipped;  ///< "dataset N at line L" of those not read
};

/// True when the first line that is not blank is "-1" (a Universal File, not a CSV).
bool LooksLikeUniversalFile(const std::string& text);

/// Parses the datasets above. Throws ModelFileError (core/io/model_file.hpp) naming the line,
/// the dataset and record and what was expected: a truncated dataset, a number that is not
/// finite, a binary dataset, an unsupported analysis or data type.
UniversalFile ParseUniversalFile(const std::string& text, const std::string& source);

/// Options of peak picking on FRFs.
struct PeakPickingOptions {
  /// A peak of the mode indicator must stand this factor above the higher of its two saddles
  /// (the lowest indicator between it and the next higher peak on each side).
  double prominence = 2.0;
  /// Peaks below this fraction of the indicator's largest value are ignored.
  double floor = 1e-6;
};

/// Modes identified from FRFs of one reference (the reference with the most FRFs; the others
/// are named in the notes): the mode indicator I(f) = sum_j |H_j(f)|^2 / max |H_j|^2 (every
/// FRF on the same abscissa), its prominent local maxima (PeakPickingOptions), each frequency
/// refined by the parabola through log I at the three bins around the maximum, its damping
/// ratio from the half-power points of I ((f2 - f1) / 2 f, NaN when the points are not both
/// inside the peak's saddles), and the shape by quadrature picking: the imaginary part of each
/// FRF's receptance at the peak (velocity / i omega, acceleration / -omega^2; linear between
/// bins; proportional to phi_response phi_reference for well
/// separated, lightly damped modes; close or repeated modes are not separated: a 55 dataset
/// from a curve fit is the remedy). Sensors "LABEL.DOF". Throws ModelFileError on FRFs with
/// different abscissae, a scalar direction (0), a response DOF given twice, or none at all.
MeasuredModes IdentifyModesFromFrfs(const UniversalFile& file,
                                    const PeakPickingOptions& options = {});

/// The file's measured modes: its 55 shapes when it has any (the mode's real part after the
/// rotation that makes its largest component real, for complex modes; sensors LABEL.DOF for
/// every node and value given), else IdentifyModesFromFrfs. Test nodes keep their labels and
/// node_positions hold the coordinates of 15 / 2411 (MatchTestNodes maps them to the model).
MeasuredModes UniversalMeasuredModes(const UniversalFile& file);

/// Reads the Universal File at path (ReadModelText's checks) and returns its measured modes.
MeasuredModes ReadMeasuredModesUniversal(const std::string& path);

/// Reads the measured modes at path: a Universal File (LooksLikeUniversalFile) or a CSV.
MeasuredModes ReadMeasuredModes(const std::string& path);

}  // namespace holzer

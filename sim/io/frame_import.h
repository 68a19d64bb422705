#pragma once
// Reading frames written by other programs back into rubble (docs/FORMATS.md, "Imports"): LAMMPS
// dump text (as the export-lammps deck writes it, or as `rubble export` does) and extended XYZ
// (as `rubble export` writes it). Columns are found by name, grains ordered by id.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/result.h"

namespace rubble::sim {

/// One imported frame, grains in id order.
struct ImportedFrame {
  std::int64_t step = 0;            ///< TIMESTEP (dump) or Step (XYZ): t = step × dt
  std::vector<double> x, y;         ///< position [m], length n
  std::vector<double> radius;       ///< R_i [m], length n
  std::vector<std::uint8_t> large;  ///< 1 for type 2 / He / size_class 2, length n
  std::vector<double> angle;        ///< orientation [rad] if the file has it, else empty
  std::vector<double> vx, vy;       ///< velocity [m/s] if the file has it, else empty
  std::vector<double> omega;        ///< angular velocity [rad/s] if the file has it, else empty

  std::size_t size() const { return x.size(); }
};

/// Every frame of a LAMMPS dump text file; needs columns id, type (1 small, 2 large), x, y and
/// radius; reads angle, vx, vy and omegaz when present.
Result<std::vector<ImportedFrame>> readLammpsDump(const std::string& path);

/// Every frame of an extended XYZ file with species H/He (or size_class), pos, radius and Step.
Result<std::vector<ImportedFrame>> readExtendedXyz(const std::string& path);

}  // namespace rubble::sim

#pragma once
// Numbers in text tables (markdown reports, comparisons): printf formats, and a dash for a value
// that does not exist (NaN: no seed reached it, no fit holds).

#include <string>

namespace rubble::sim {

/// `v` formatted with the printf `spec` (one double conversion, e.g. "%.4g"); "—" if not finite.
std::string formatNumber(double v, const char* spec = "%.4g");
/// "mean ± error" (error with two significant digits), "mean" when the error is 0, "—" for NaN.
std::string formatPlusMinus(double mean, double error, const char* spec = "%.4g");

}  // namespace rubble::sim

#pragma once
// Runs grouped by parameter point (every scene key equal but the seed), with the mean ± standard
// error over their seeds of Ψ∞, τ, d̄_s, d̄_l and α_S: the table of a sweep's report
// (points.md, points.csv, points.json; docs/CAMPAIGNS.md, "Report").

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "sim/analysis/seed_stats.h"
#include "sim/io/run_directory.h"

namespace rubble::sim {

/// Every scene key's value but the seed's (and the name's): runs with one key are seeds of one
/// parameter point.
std::string pointKey(const SceneDef& scene);

/// One parameter point and its seeds.
struct PointStats {
  std::string label;                 ///< the keys that differ between points: "mu = 0.5"
  /// Those keys (last part of the name: "mu") and their values ("0.5"), in the scene's order.
  std::vector<std::pair<std::string, std::string>> varying;
  SceneDef scene;                    ///< the scene of its first run
  std::vector<std::string> runs;     ///< run directories, in the order given
  std::vector<std::uint64_t> seeds;  ///< their init.seed
  SeedStats psiInf, tau;  ///< of the fit each run shows (sim/analysis/run_analysis.h); only
                          ///< when every seed's fit is determined (else all NaN, n = 0: the
                          ///< seeds that plateau early would bias the mean)
  int fitsDetermined = 0;  ///< seeds whose shown fit is determined (of seeds.size())
  SeedStats dSmall, dLarge, alphaS;  ///< mobility [m] and sliding fraction over the first τ quakes
};

/// How a label writes its values: as the scene file does ("10000.0", "inf": the tables, whose
/// labels name points as their scene keys do), or as a scientist does ("10⁴", "∞": a figure's
/// point labels).
enum class LabelNumbers { Scene, Readable };

/// "key = value, ..." of the point's varying keys but those in `leaveOut` ("" if none is left);
/// a key found in `names` (e.g. "inertia_scale" -> "J*") is written by that name.
std::string pointLabel(const PointStats& point, const std::vector<std::string>& leaveOut = {},
                       LabelNumbers numbers = LabelNumbers::Scene,
                       const std::map<std::string, std::string>& names = {});

/// A scene value's text (PointStats::varying) as a scientist writes it: a power of ten from 10³
/// up or 10⁻³ down as "10⁴", "10⁻³"; other numbers from 10⁴ up or below 10⁻³ as "2.5×10⁴"; the
/// rest with up to 4 significant digits ("0.8", "1.25", "100"); ±inf as "∞", "−∞"; a minus as
/// "−". Text that is not a number ("true", "\"auto\"") is returned as it is.
std::string readableValue(const std::string& sceneText);

/// The points of `runs`, in the order of their first run.
std::vector<PointStats> groupByPoint(const std::vector<RunRecord>& runs);

/// points.md: one row per point, "mean ± se (n)" per quantity; undetermined cells say so.
std::string pointTableMarkdown(const std::vector<PointStats>& points);
/// points.csv: label, seeds, then n, mean, se of each quantity (empty where undetermined).
std::string pointTableCsv(const std::vector<PointStats>& points);
/// points.json.
std::string pointTableJson(const std::vector<PointStats>& points);

}  // namespace rubble::sim

#include "sim/analysis/series.h"

#include <cmath>
#include <type_traits>
#include <vector>

#include "sim/observables.h"
#include "sim/world.h"

namespace rubble::sim {
namespace {

#define RUBBLE_COL(name, unit, doc, field, integer)                                   \
  {                                                                                   \
    name, unit, doc, [](const SeriesRow& r) { return static_cast<double>(r.field); }, \
        [](SeriesRow& r, double v) {                                                  \
          r.field = static_cast<std::remove_reference_t<decltype(r.field)>>(v);       \
        },                                                                            \
        integer                                                                       \
  }

}  // namespace

const std::vector<SeriesColumn>& seriesColumns() {
  static const std::vector<SeriesColumn> defs = {
      RUBBLE_COL("quake", "", "quakes so far (0 = after the initial collapse)", quake, true),
      RUBBLE_COL("time", "s", "time of the period end", time, false),
      RUBBLE_COL("psi", "", "segregation degree psi, paper eq. 3 (1 = mixed)", psi, false),
      RUBBLE_COL("Psi", "", "normalised segregation Psi, paper eq. 4 (0 mixed, 1 segregated)",
                 bigPsi, false),
      RUBBLE_COL("kinetic", "J", "kinetic energy (translation + rotation) at the period end",
                 kinetic, false),
      RUBBLE_COL("rotational", "J", "of which rotation", rotational, false),
      RUBBLE_COL("max_speed", "m/s", "largest grain speed at the period end", maxSpeed, false),
      RUBBLE_COL("contacts", "", "touching grain pairs at the period end", contacts, true),
      RUBBLE_COL("coordination", "", "mean contacts per grain, 2 contacts / n", coordination,
                 false),
      RUBBLE_COL("max_overlap", "", "largest overlap / smaller radius over the period's steps",
                 maxOverlap, false),
      RUBBLE_COL("alpha_s", "", "sliding fraction over all contact-steps of the period",
                 slidingFraction, false),
      RUBBLE_COL("alpha_s_rest", "", "sliding fraction of the contacts at the period end",
                 restSliding, false),
      RUBBLE_COL("com_offset", "m", "distance of the centre of mass from O", comOffset, false),
      RUBBLE_COL("com_kinetic", "J", "kinetic energy of the centre-of-mass motion", comKinetic,
                 false),
      RUBBLE_COL("d_all", "m", "mean displacement since the previous period end", dAll, false),
      RUBBLE_COL("d_small", "m", "mean displacement of small grains", dSmall, false),
      RUBBLE_COL("d_large", "m", "mean displacement of large grains", dLarge, false),
      RUBBLE_COL("mode_1", "", "angular Fourier amplitude A_1 of surface large grains", modes[0],
                 false),
      RUBBLE_COL("mode_2", "", "A_2", modes[1], false),
      RUBBLE_COL("mode_3", "", "A_3", modes[2], false),
      RUBBLE_COL("mode_4", "", "A_4", modes[3], false),
      RUBBLE_COL("mode_5", "", "A_5", modes[4], false),
      RUBBLE_COL("mode_6", "", "A_6", modes[5], false),
      RUBBLE_COL("mode_7", "", "A_7", modes[6], false),
      RUBBLE_COL("mode_8", "", "A_8", modes[7], false),
      RUBBLE_COL("lobes", "", "number of lobes: the dominant mode if A_k > 3x noise, else 0", lobes,
                 true),
      RUBBLE_COL("lobe_significance", "", "A_dominant / noise of randomly placed grains",
                 lobeSignificance, false),
      RUBBLE_COL("steps", "", "steps integrated in the period", steps, true),
      RUBBLE_COL("rest_skipped", "", "1 if rest detection ended the period early", restSkipped,
                 true),
  };
  return defs;
}

#undef RUBBLE_COL

SeriesRow observePeriodEnd(const World& world, const GrainState* previous) {
  const GrainModel& m = world.model();
  const GrainState& s = world.state();
  SeriesRow row;
  row.quake = world.period();
  row.time = world.time();
  row.psi = segregationPsi(m, s);
  row.bigPsi = normalizedPsi(m, s);
  row.kinetic = kineticEnergy(m, s);
  row.rotational = rotationalEnergy(m, s);
  row.maxSpeed = maxSpeed(s);
  const ContactTotals totals = world.backend().totals();
  std::vector<ContactSample> contacts;
  world.backend().contacts(m, s, contacts);
  row.contacts = static_cast<std::int64_t>(contacts.size());
  row.coordination = 2.0 * static_cast<double>(contacts.size()) / static_cast<double>(m.size());
  row.maxOverlap = totals.maxOverlapRatio;
  row.slidingFraction = totals.contactSteps > 0 ? static_cast<double>(totals.slidingSteps) /
                                                      static_cast<double>(totals.contactSteps)
                                                : 0.0;
  std::int64_t slidingNow = 0;
  for (const ContactSample& c : contacts) slidingNow += c.sliding;
  row.restSliding = contacts.empty()
                        ? 0.0
                        : static_cast<double>(slidingNow) / static_cast<double>(contacts.size());
  const CentreOfMass com = centreOfMass(m, s);
  row.comOffset = com.offset();
  row.comKinetic = com.kinetic;
  if (previous && previous->size() == s.size()) {
    double all = 0.0, small = 0.0, large = 0.0;
    std::size_t nl = 0;
    for (std::size_t i = 0; i < m.size(); ++i) {
      const double d = std::hypot(s.x[i] - previous->x[i], s.y[i] - previous->y[i]);
      all += d;
      if (m.large[i]) {
        large += d;
        ++nl;
      } else {
        small += d;
      }
    }
    const std::size_t ns = m.size() - nl;
    row.dAll = all / static_cast<double>(m.size());
    row.dSmall = ns ? small / static_cast<double>(ns) : 0.0;
    row.dLarge = nl ? large / static_cast<double>(nl) : 0.0;
  }
  const AngularModes modes = surfaceLargeGrainModes(m, s);
  for (int k = 1; k <= kAngularModes; ++k) row.modes[k - 1] = modes.amplitude[k];
  row.lobes = modes.lobes;
  row.lobeSignificance = modes.significance;
  row.steps = world.stepsIntegratedInPeriod();
  row.restSkipped = world.skippedRest() ? 1 : 0;
  return row;
}

}  // namespace rubble::sim

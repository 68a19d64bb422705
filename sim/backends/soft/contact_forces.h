#pragma once
// The pair loop of the soft backend: the contact law (contact_law.h) over every listed pair,
// adding each contact's force and torque to both grains. Its inputs are explicit: the pair arrays
// of the neighbour list, the part of them it handles, the scene's ContactParams, the grain arrays
// it reads and the force sums it adds to, the step; it fills that part's ContactTotals.
//
// Geometry: n = (r_j - r_i)/|r_j - r_i|, t̂ = (-n_y, n_x), overlap δ = R_i + R_j - |r_j - r_i|.
// Normal: approach speed v_n = (v_i - v_j)·n from the predicted velocities v(t+dt) ≈
// v(t+dt/2) + a(t) dt/2 (second-order accurate, where the half-step velocity would lag the
// dashpot by dt/2). Tangential: relative contact-point velocity
// v_t = (v_i - v_j)·t̂ + ω_i R_i + ω_j R_j at the half step, the velocity that moved the grains,
// so ξ += v_t dt is the slip over the step. Forces on i: -f_n n + F_t t̂; on j the opposite;
// torques R_i F_t on i and R_j F_t on j (both signs follow from r × F with levers ±R n).
// Contact start and (attractive law) end are sampled impulse-exactly: see onsetTime().
//
// The order of the sums fixes the bits: every grain's force is the field's plus its contacts'
// in increasing order of the partner's index — the order of one plain loop over the sorted list.
// How the loop runs, keeping that order: (1) a branch-free pass collects the pairs that touch now
// or touched at the last step (about half of the listed ones at rest, in no order a branch
// predictor could learn); then, block by block of those, (2) their inputs are gathered into
// contiguous arrays, (3) the law runs over the block without a branch, vectorised (isa.h), and
// (4) the forces are added to the grains in pair order.
//
// Threads: the grains are cut into parts of consecutive indices, each with the rows of the list
// whose first grain it holds. A part adds forces only to its own grains: a pair whose second
// grain belongs to a later part is evaluated again by that part (its "incoming" pairs, from the
// pair state as it was at the start of the step), which adds the second grain's share first, as
// the partner index order requires. So any number of parts gives the bits of one.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "sim/backend.h"
#include "sim/backends/soft/contact_law.h"
#include "sim/backends/soft/isa.h"

namespace rubble::sim::soft {

/// The neighbour list's arrays, each of length count.
struct PairArrays {
  std::size_t count = 0;                  ///< listed pairs (typ. 2-3 per grain at rest)
  const std::uint32_t* first = nullptr;   ///< grain i of each pair, i < j, sorted by (i, j)
  const std::uint32_t* second = nullptr;  ///< grain j of each pair
  double* history = nullptr;              ///< tangential displacement ξ [m], updated
  std::uint8_t* touching = nullptr;       ///< 1 if the pair overlapped at the last step, updated
  const double* radiusSum = nullptr;      ///< R_i + R_j [m] (constant while the list lives)
  const double* invRadiusMax = nullptr;   ///< max(1/R_i, 1/R_j) [1/m] (likewise)
};

/// The share of the list one call handles: its grains, their rows, and the incoming pairs.
struct PairPart {
  std::uint32_t grainBegin = 0, grainEnd = 0;  ///< the grains [begin, end) it adds forces to
  std::size_t pairBegin = 0, pairEnd = 0;      ///< its rows: the pairs whose first grain it holds
  const std::uint32_t* incoming = nullptr;     ///< pairs (i, j), i < grainBegin <= j < grainEnd,
                                               ///< in list order
  std::size_t incomingCount = 0;
  const double* incomingHistory = nullptr;         ///< their ξ at the start of the step [m]
  const std::uint8_t* incomingTouching = nullptr;  ///< their touching flag then
};

/// The grain arrays the kernel reads, and the force sums it adds to; each of length n.
struct GrainArrays {
  const double* x = nullptr;       ///< position at t + dt [m]
  const double* y = nullptr;       ///< position at t + dt [m]
  const double* vx = nullptr;      ///< half-step velocity v(t + dt/2) [m/s] (tangential slip)
  const double* vy = nullptr;      ///< half-step velocity v(t + dt/2) [m/s]
  const double* omegaR = nullptr;  ///< ω R of the half step: the spin's contact-point speed
                                   ///< [m/s]
  const double* vpx = nullptr;     ///< predicted velocity v(t + dt) [m/s] (dashpot)
  const double* vpy = nullptr;     ///< predicted velocity v(t + dt) [m/s]
  const double* radius = nullptr;  ///< R_i [m]
  double* fx = nullptr;            ///< force sum [N], added to
  double* fy = nullptr;            ///< force sum [N], added to
  double* torque = nullptr;        ///< torque sum [N m], added to
};

struct LawBlock;

/// The pair loop's working memory, one per part (allocation-free once grown to the list): the
/// engaged pairs and one block of the law's inputs and outputs.
class ContactScratch {
 public:
  ContactScratch();
  ~ContactScratch();
  ContactScratch(ContactScratch&&) noexcept;
  /// Room for `pairs` engaged pairs.
  void reserve(std::size_t pairs);
  std::uint32_t* engaged() { return engaged_.data(); }
  /// Bytes it holds.
  std::size_t memoryBytes() const;
  LawBlock& block() { return *block_; }

 private:
  std::vector<std::uint32_t> engaged_;
  std::unique_ptr<LawBlock> block_;
};

/// One variant of the pair loop over one part. dt [s] = 0 at attach: no slip accumulates and
/// contacts found then count as established. Fills `totals` for the part's own rows: contacts
/// (and sliding) now, contactSteps (and slidingSteps) of this step, and maxOverlapRatio with its
/// pair if a ratio exceeds the value `totals` brings in. scratch needs room for the part's pairs.
using ContactKernel = void (*)(const ContactParams& params, const PairArrays& pairs,
                               const PairPart& part, const GrainArrays& grains, double dt,
                               ContactTotals& totals, ContactScratch& scratch);

/// The kernel table, normal law × rotation × sliding bookkeeping × instruction set, each a
/// template instance so no choice is branched on per contact. rotation = some grain has 1/J > 0;
/// sliding = count sliding pairs for α_S (SoftDef::trackSliding); isa must be supported.
ContactKernel contactKernel(bool attractive, bool rotation, bool sliding, Isa isa);

}  // namespace rubble::sim::soft

#pragma once
// The scene: every parameter of a run, with the paper's defaults (docs/PHYSICS.md, paper §II).
// Def structs in the style of Box2D's b2WorldDef: each field says its unit and typical value.
// The key names used in scene files are listed, with their ranges, in sim/io/scene_params.cpp.

#include <cmath>
#include <cstdint>
#include <string>

namespace rubble::sim {

/// The two grain populations (paper §II: 200 large in [0.8,1.2], 800 small in [0.4,0.6]).
struct GrainsDef {
  int nLarge = 200;           ///< number of large grains; paper 200
  int nSmall = 800;           ///< number of small grains; paper 800
  double largeMin = 0.8;      ///< smallest large radius [m]; paper 0.8
  double largeMax = 1.2;      ///< largest large radius [m]; paper 1.2
  double smallMin = 0.4;      ///< smallest small radius [m]; paper 0.4
  double smallMax = 0.6;      ///< largest small radius [m]; paper 0.6
  double massScale = 1.0;     ///< m*, mass of a grain of radius R* = 1 [kg]; paper 1
  double inertiaScale = 1.0;  ///< J*, J_i = J* m_i R_i^2/2; paper 1e-2…1e4, inf = frozen
};

/// Contact law (paper §II: linear spring-dashpot normal force, Cundall tangential spring).
struct ContactDef {
  double kn = 1e4;                 ///< normal stiffness k_n [N/m]; paper 1e4
  double gamma = 30.0;             ///< normal dashpot γ, force γ v_n [kg/s]; paper 30
  double ktOverKn = 2.0 / 7.0;     ///< k_t / k_n; paper 2/7
  double mu = 0.8;                 ///< Coulomb friction μ; paper 0.3…0.8
  bool attractiveDashpot = false;  ///< allow f_n < 0 at the end of a contact; default never
};

/// The central field F_i = -s(t) m_i g r_i / R_ast (paper eq. 1).
struct FieldDef {
  double g = 1.0;                 ///< surface gravity g [m/s^2]; paper 0.5…2
  double rAst = 0.0;              ///< R_ast [m]; 0 = auto: sqrt(Σ R_i^2 / φ) (docs/SCENE.md)
  double packingFraction = 0.82;  ///< φ used by the auto R_ast rule; 2D random packing ≈ 0.82
  /// What the field pulls toward (docs/PHYSICS.md, "The centre-of-mass mode"): "origin", the
  /// fixed point O (paper §II: "a central force directed towards O"); "com", the pile's centre of
  /// mass (paper §II: "toward the overall center of mass"). In a linear field the two differ only
  /// in the centre-of-mass mode, which "com" removes at each period start; with "origin" that mode
  /// is parametrically unstable for some g, T, T_S (a quake's multiplier above 1: stabilityOfCom).
  std::string centre = "origin";
  /// centre == "com": the field pulls toward the pile's centre of mass.
  bool towardCentreOfMass() const { return centre == "com"; }
};

/// The quake schedule: s = -1 on [N T, N T + T_S] for N ≥ 1, +1 otherwise (paper §II).
struct QuakeDef {
  double period = 12.5;    ///< T [s]; paper 12.5
  double duration = 1.25;  ///< T_S [s]; paper 1.25 (0.5…1.75 studied)
};

/// Initial ring placement (paper §II: concentric rings about O, mixed sizes).
struct InitDef {
  std::uint64_t seed = 1;        ///< seed of the radii and the shuffle (mt19937_64)
  double gap = 0.05;             ///< clearance between neighbours on and across rings [m]
  double relaxOverlap = 0.01;    ///< before stepping, relax overlaps above this fraction of the
                                 ///< smaller radius by steepest descent (0 = never)
  double collapseDamping = 0.0;  ///< β [1/s]: an extra drag -β m v on every grain during the
                                 ///< initial collapse (period 0) only; 0 = the paper's collapse.
                                 ///< Large piles implode without it (docs/PERFORMANCE.md):
                                 ///< typ. 8 sqrt(g/R_ast), 1 /s for 10^4 grains
};

/// Soft-sphere backend tuning (sim/backends/soft).
struct SoftDef {
  double skin = 0.3;         ///< Verlet-list skin [m]; list rebuilt when a grain moves skin/2
  bool trackSliding = true;  ///< count sliding contact-steps for α_S
  int threads = 1;           ///< threads a step runs on (0 = the machine's cores, fewer for
                             ///< small piles); every count gives the same bits
};

/// Box2D backend tuning (sim/backends/box2d).
struct Box2dDef {
  double dt = 1.0 / 120.0;             ///< Box2D time step [s]; rigid contacts need no 5e-4 s
  int velocityIterations = 8;          ///< b2World::Step velocity iterations; Box2D default 8
  int positionIterations = 3;          ///< b2World::Step position iterations; Box2D default 3
  double restitutionThreshold = 0.01;  ///< approach speed below which Box2D does not bounce
                                       ///< [m/s]; Box2D's default 1 m/s kills every bounce here
};

/// Rest detection: skip the rest of a period once the pile is still (docs/SPEED_VS_ERROR.md).
struct RestDef {
  bool detect = false;           ///< skip to the period end once at rest
  double keThreshold = 1e-6;     ///< translational kinetic energy per grain below which the pile
                                 ///< is at rest [J]
  double speedThreshold = 1e-3;  ///< largest grain speed below which the pile is at rest [m/s]
  double minSettle = 2.0;        ///< never skip before this long after a quake ends [s]
};

/// Health checks run by the World while it steps (docs/STABILITY.md).
struct HealthDef {
  double maxOverlap = 0.2;     ///< stop when an overlap exceeds this fraction of the smaller radius
  double energyGrowth = 0.05;  ///< stop when mechanical energy rises by this fraction of the
                               ///< kinetic + contact energy between checks outside quakes
};

/// Departures from the model as the paper states it, for the search of issue 14 (docs/FLYWHEELS.md,
/// "Departures"). Each is off by default; a scene that turns one on is no longer the paper's model.
struct DepartureDef {
  double spinDrag = 0.0;  ///< c [1/s]: a viscous drag -c J ω on every grain's spin, integrated
                          ///< exactly after each step, ω ← ω e^{-c dt} (docs/FLYWHEELS.md eq. D1);
                          ///< 0 = the paper's law. Soft backend only.
  double torqueDamping = 0.0;  ///< α in [0, 1): local damping of the torques (Cundall's
                               ///< non-viscous damping on rotation only), each half kick of
                               ///< velocity Verlet uses τ_i − α |τ_i| sign ω_i instead of τ_i
                               ///< (docs/FLYWHEELS.md eq. D2); 0 = the paper's law. Soft only.
  // The contact-law departures (D3-D5) run the portable pair loop of
  // sim/backends/soft/departure_law.h instead of the paper's vectorised kernels.
  double tangentialDamping = 0.0;  ///< x ≥ 0: a tangential dashpot γ_t = x γ, F_t = −k_t ξ − γ_t v_t
                                   ///< capped at μ f_n (docs/FLYWHEELS.md eq. D3); 0 = the paper's
  double rollingFriction = 0.0;    ///< μ_r ≥ 0: a rolling torque μ_r R_eff f_n against ω_i − ω_j
                                   ///< (eq. D4); 0 = the paper's law
  double rollingOmega = 1e-3;      ///< ω_c [rad/s]: below |ω_i − ω_j| = ω_c the rolling torque
                                   ///< falls linearly to 0 (eq. D4), so a stopped pair stays still
  bool slideReset = false;         ///< the tangential history ξ set to 0 whenever the contact
                                   ///< slides, instead of Cundall's |ξ| = μ f_n / k_t (eq. D5)
  // Departures of the integration (D6, D7) and of the grains (D8).
  bool spinReset = false;          ///< every ω_i set to 0 at each quake's start, t = N T (eq. D6)
  double forceDamping = 0.0;       ///< α in [0, 1): local damping of the forces, each half kick
                                   ///< uses F_i − α |F_i| sign v_i per component (eq. D7; with
                                   ///< torqueDamping = α: Cundall's local damping of PFC codes)
  std::string inertiaRule = "grain";  ///< which inertia J* scales (eq. D8): "grain", the paper's
                                      ///< J_i = J* m_i R_i²/2; "reference", J_i = J* m* R*²/2
                                      ///< (R* = 1 m) for every grain, J* in the units m* R*²

  /// Some departure of the contact law (D3-D5) is on: the portable pair loop runs.
  bool contactLaw() const { return tangentialDamping > 0.0 || rollingFriction > 0.0 || slideReset; }
};

/// Everything a run needs. One scene file = one SceneDef.
struct SceneDef {
  std::string name = "unnamed";  ///< label for pictures and summaries
  std::string backend = "soft";  ///< physics backend: soft | box2d
  double dt = 5e-4;              ///< soft time step [s] (velocity Verlet); paper 5e-4
  bool allowUnstableDt = false;  ///< run even if dt is past a computed stability limit
  GrainsDef grains;
  ContactDef contact;
  FieldDef field;
  QuakeDef quake;
  InitDef init;
  SoftDef soft;
  Box2dDef box2d;
  RestDef rest;
  HealthDef health;
  DepartureDef departure;

  /// Total grain count.
  int grainCount() const { return grains.nLarge + grains.nSmall; }
  /// Tangential stiffness k_t = (k_t/k_n) k_n [N/m]; paper 2 k_n / 7.
  double kt() const { return contact.ktOverKn * contact.kn; }
};

}  // namespace rubble::sim

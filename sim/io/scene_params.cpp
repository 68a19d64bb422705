#include "sim/io/scene_params.h"

#include <cmath>
#include <cstring>

namespace rubble::sim {
namespace {

constexpr double kInf = INFINITY;

#define RUBBLE_REF(member) [](SceneDef& s) -> void* { return &s.member; }

const Param kParams[] = {
    {"name", ParamKind::String, 0, 0, "", "label for pictures and summaries", RUBBLE_REF(name)},
    {"backend", ParamKind::String, 0, 0, "", "physics backend", RUBBLE_REF(backend), "soft|box2d"},
    {"dt", ParamKind::Double, 1e-7, 0.1, "s", "soft time step, velocity Verlet; paper 5e-4",
     RUBBLE_REF(dt)},
    {"allow_unstable_dt", ParamKind::Bool, 0, 1, "",
     "run even when dt is past a computed stability limit", RUBBLE_REF(allowUnstableDt)},

    {"grains.n_large", ParamKind::Int, 0, 1e7, "", "large grains; paper 200",
     RUBBLE_REF(grains.nLarge)},
    {"grains.n_small", ParamKind::Int, 0, 1e7, "", "small grains; paper 800",
     RUBBLE_REF(grains.nSmall)},
    {"grains.large_min", ParamKind::Double, 1e-3, 1e3, "m", "smallest large radius; paper 0.8",
     RUBBLE_REF(grains.largeMin)},
    {"grains.large_max", ParamKind::Double, 1e-3, 1e3, "m", "largest large radius; paper 1.2",
     RUBBLE_REF(grains.largeMax)},
    {"grains.small_min", ParamKind::Double, 1e-3, 1e3, "m", "smallest small radius; paper 0.4",
     RUBBLE_REF(grains.smallMin)},
    {"grains.small_max", ParamKind::Double, 1e-3, 1e3, "m", "largest small radius; paper 0.6",
     RUBBLE_REF(grains.smallMax)},
    {"grains.mass_scale", ParamKind::Double, 1e-6, 1e6, "kg",
     "m*, mass of a grain of radius 1 (m_i = m* R_i^2); paper 1", RUBBLE_REF(grains.massScale)},
    {"grains.inertia_scale", ParamKind::Double, 1e-6, kInf, "",
     "J*, J_i = J* m_i R_i^2 / 2; paper 1e-2..1e4, inf freezes rotation",
     RUBBLE_REF(grains.inertiaScale)},

    {"contact.kn", ParamKind::Double, 1e-3, 1e12, "N/m", "normal stiffness k_n; paper 1e4",
     RUBBLE_REF(contact.kn)},
    {"contact.gamma", ParamKind::Double, 0, 1e9, "kg/s",
     "normal dashpot, force gamma * v_n; paper 30", RUBBLE_REF(contact.gamma)},
    {"contact.kt_over_kn", ParamKind::Double, 0, 10, "", "k_t / k_n; paper 2/7",
     RUBBLE_REF(contact.ktOverKn)},
    {"contact.mu", ParamKind::Double, 0, 100, "", "Coulomb friction; paper 0.3..0.8",
     RUBBLE_REF(contact.mu)},
    {"contact.attractive_dashpot", ParamKind::Bool, 0, 1, "",
     "let the dashpot pull (f_n < 0) at the end of a contact; default never",
     RUBBLE_REF(contact.attractiveDashpot)},

    {"field.g", ParamKind::Double, 0, 1e6, "m/s^2", "surface gravity; paper 0.5..2",
     RUBBLE_REF(field.g)},
    {"field.r_ast", ParamKind::Double, 0, 1e9, "m",
     "aggregate radius R_ast; auto = sqrt(sum R_i^2 / packing_fraction)", RUBBLE_REF(field.rAst),
     nullptr, true},
    {"field.packing_fraction", ParamKind::Double, 0.1, 0.9069, "",
     "area fraction used by the auto R_ast rule; 2D random packing ~0.82",
     RUBBLE_REF(field.packingFraction)},
    {"field.centre", ParamKind::String, 0, 0, "",
     "what the field pulls toward: origin = the fixed point O, com = the pile's centre of mass "
     "(its mode removed at each period start; docs/PHYSICS.md)",
     RUBBLE_REF(field.centre), "origin|com"},

    {"quake.period", ParamKind::Double, 1e-3, 1e6, "s", "quake period T; paper 12.5",
     RUBBLE_REF(quake.period)},
    {"quake.duration", ParamKind::Double, 0, 1e6, "s",
     "quake duration T_S (field reversed); paper 1.25", RUBBLE_REF(quake.duration)},

    {"init.seed", ParamKind::Seed, 0, 9.2e18, "", "seed of radii and shuffle (mt19937_64)",
     RUBBLE_REF(init.seed)},
    {"init.gap", ParamKind::Double, 0, 100, "m", "clearance between neighbours on the rings",
     RUBBLE_REF(init.gap)},
    {"init.relax_overlap", ParamKind::Double, 0, 1, "",
     "relax initial overlaps above this fraction of the smaller radius before stepping (0 = off)",
     RUBBLE_REF(init.relaxOverlap)},
    {"init.collapse_damping", ParamKind::Double, 0, 1e3, "1/s",
     "extra drag -beta m v on every grain in the initial collapse only (0 = the paper's); large "
     "piles implode without it",
     RUBBLE_REF(init.collapseDamping)},

    {"soft.skin", ParamKind::Double, 1e-3, 100, "m",
     "Verlet-list skin: each grain's margin is at most skin/2 (from its speed); rebuilt when a "
     "grain moves past its margin",
     RUBBLE_REF(soft.skin)},
    {"soft.track_sliding", ParamKind::Bool, 0, 1, "", "count sliding contact-steps for alpha_S",
     RUBBLE_REF(soft.trackSliding)},
    {"soft.threads", ParamKind::Int, 0, 1024, "",
     "threads a step runs on (0 = the machine's cores, fewer for small piles); same bits for any",
     RUBBLE_REF(soft.threads)},

    {"departure.spin_drag", ParamKind::Double, 0, 1e6, "1/s",
     "spin drag c, omega decays as e^(-c t); a departure from the paper (docs/FLYWHEELS.md)",
     RUBBLE_REF(departure.spinDrag)},
    {"departure.torque_damping", ParamKind::Double, 0, 0.99, "",
     "local torque damping alpha, J dw/dt = tau - alpha abs(tau) sign(w); a departure from the paper "
     "(docs/FLYWHEELS.md)",
     RUBBLE_REF(departure.torqueDamping)},
    {"departure.tangential_damping", ParamKind::Double, 0, 1e3, "",
     "tangential dashpot gamma_t = x gamma, F_t = -k_t xi - gamma_t v_t capped at mu f_n; a "
     "departure from the paper (docs/FLYWHEELS.md D3)",
     RUBBLE_REF(departure.tangentialDamping)},
    {"departure.rolling_friction", ParamKind::Double, 0, 10, "",
     "rolling resistance mu_r, a torque mu_r R_eff f_n against w_i - w_j; a departure from the "
     "paper (docs/FLYWHEELS.md D4)",
     RUBBLE_REF(departure.rollingFriction)},
    {"departure.rolling_omega", ParamKind::Double, 1e-9, 1e3, "rad/s",
     "below this relative spin the rolling torque falls linearly to 0 (D4)",
     RUBBLE_REF(departure.rollingOmega)},
    {"departure.slide_reset", ParamKind::Bool, 0, 1, "",
     "tangential history xi set to 0 whenever a contact slides, not Cundall's mu f_n / k_t; a "
     "departure from the paper (docs/FLYWHEELS.md D5)",
     RUBBLE_REF(departure.slideReset)},
    {"departure.spin_reset", ParamKind::Bool, 0, 1, "",
     "every spin set to 0 at each quake's start; a departure from the paper (docs/FLYWHEELS.md D6)",
     RUBBLE_REF(departure.spinReset)},
    {"departure.force_damping", ParamKind::Double, 0, 0.99, "",
     "local force damping alpha, m dv/dt = F - alpha abs(F) sign(v) per component; a departure "
     "from the paper (docs/FLYWHEELS.md D7)",
     RUBBLE_REF(departure.forceDamping)},
    {"departure.inertia_rule", ParamKind::String, 0, 0, "",
     "what J* scales: grain = J* m_i R_i^2 / 2 (paper), reference = J* m* / 2 for every grain; "
     "reference is a departure (docs/FLYWHEELS.md D8)",
     RUBBLE_REF(departure.inertiaRule), "grain|reference"},

    {"box2d.dt", ParamKind::Double, 1e-6, 0.1, "s", "Box2D time step; rigid contacts",
     RUBBLE_REF(box2d.dt)},
    {"box2d.velocity_iterations", ParamKind::Int, 1, 1000, "", "Box2D velocity iterations",
     RUBBLE_REF(box2d.velocityIterations)},
    {"box2d.position_iterations", ParamKind::Int, 1, 1000, "", "Box2D position iterations",
     RUBBLE_REF(box2d.positionIterations)},
    {"box2d.restitution_threshold", ParamKind::Double, 0, 100, "m/s",
     "approach speed below which Box2D contacts do not bounce (its default 1 m/s is too high)",
     RUBBLE_REF(box2d.restitutionThreshold)},

    {"rest.detect", ParamKind::Bool, 0, 1, "", "skip to the period end once the pile is at rest",
     RUBBLE_REF(rest.detect)},
    {"rest.ke_threshold", ParamKind::Double, 0, 1e9, "J",
     "translational kinetic energy per grain below which the pile is at rest",
     RUBBLE_REF(rest.keThreshold)},
    {"rest.speed_threshold", ParamKind::Double, 0, 1e9, "m/s",
     "largest grain speed below which the pile is at rest", RUBBLE_REF(rest.speedThreshold)},
    {"rest.min_settle", ParamKind::Double, 0, 1e6, "s",
     "never skip before this long after a quake ends", RUBBLE_REF(rest.minSettle)},

    {"health.max_overlap", ParamKind::Double, 1e-3, 1.0, "",
     "stop when an overlap exceeds this fraction of the smaller radius",
     RUBBLE_REF(health.maxOverlap)},
    {"health.energy_growth", ParamKind::Double, 1e-6, 1e6, "",
     "stop when energy grows by this fraction of kinetic+contact energy outside quakes",
     RUBBLE_REF(health.energyGrowth)},
};

#undef RUBBLE_REF

}  // namespace

std::span<const Param> sceneParams() { return kParams; }

const Param* findParam(const char* key) {
  for (const Param& p : kParams)
    if (std::strcmp(p.key, key) == 0) return &p;
  return nullptr;
}

}  // namespace rubble::sim

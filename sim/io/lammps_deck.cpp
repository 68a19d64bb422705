#include "sim/io/lammps_deck.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim/io/scene_io.h"
#include "sim/observables.h"
#include "sim/world.h"

namespace rubble::sim {
namespace {

// Formatted text of any length (the deck's blocks run to a kilobyte).
void append(std::string& out, const char* fmt, auto... args) {
  const int n = std::snprintf(nullptr, 0, fmt, args...);
  if (n <= 0) return;
  const std::size_t at = out.size();
  out.resize(at + static_cast<std::size_t>(n) + 1);
  std::snprintf(out.data() + at, static_cast<std::size_t>(n) + 1, fmt, args...);
  out.resize(at + static_cast<std::size_t>(n));
}

// The shortest text that reads back as the same double (0.8, not 0.80000000000000004).
std::string num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string dataFile(const SceneDef& scene, const World& world) {
  const GrainModel& m = world.model();
  const GrainState& s = world.state();
  double extent = 0.0;
  for (std::size_t i = 0; i < m.size(); ++i)
    extent = std::max(extent, std::hypot(s.x[i], s.y[i]) + m.radius[i]);
  std::string out;
  append(out, "rubble initial grains of scene '%s' (seed %llu)\n\n%zu atoms\n2 atom types\n\n",
         scene.name.c_str(), static_cast<unsigned long long>(scene.init.seed), m.size());
  // Room for the quakes' expansion; boundary s s p shrink-wraps to the grains anyway.
  const double box = 4.0 * extent;
  append(out, "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n-0.5 0.5 zlo zhi\n\n", -box, box, -box,
         box);
  // atom-ID type diameter density x y z. The deck resets every mass with set density/disc
  // (below); the density written here is that same m* / π.
  out += "Atoms # sphere\n\n";
  for (std::size_t i = 0; i < m.size(); ++i)
    append(out, "%zu %d %.17g %.17g %.17g %.17g 0\n", i + 1, m.large[i] ? 2 : 1, 2.0 * m.radius[i],
           scene.grains.massScale / std::numbers::pi, s.x[i], s.y[i]);
  return out;
}

}  // namespace

std::string lammpsRefusal(const SceneDef& scene) {
  // The deck writes the paper's law in the field toward O; anything else would run silently as
  // that law in LAMMPS, so it is refused by name.
  if (const std::vector<std::string> d = sceneDepartures(scene); !d.empty())
    return d.front() + " is a departure from the paper's model that the LAMMPS deck does not "
           "write (it runs the paper's law only); set it back to its default to export";
  if (scene.field.towardCentreOfMass())
    return "field.centre = " + scene.field.centre + " is not written by the LAMMPS deck (its field "
           "pulls toward the fixed point O); export with field.centre = origin";
  const double j = scene.grains.inertiaScale;
  if (j == 1.0 || std::isinf(j)) return "";
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "grains.inertia_scale = %g cannot be expressed in stock LAMMPS: its integrators "
                "give a disc its own moment of inertia m R^2/2 (nve/sphere disc, J* = 1) or "
                "keep it from turning (nve, J* = inf), and no stock fix scales a grain's inertia; "
                "set grains.inertia_scale to 1 or inf",
                j);
  return buf;
}

Result<LammpsDeck> makeLammpsDeck(const SceneDef& scene, const World& world, std::int64_t quakes,
                                  std::int64_t dumpEvery) {
  if (std::string why = lammpsRefusal(scene); !why.empty()) return Error{why};
  if (quakes < 0 || dumpEvery < 1) return Error{"quakes must be >= 0 and dump-every >= 1"};
  const GrainModel& m = world.model();
  const bool frozen = std::isinf(scene.grains.inertiaScale);
  const std::int64_t S = world.stepsPerPeriod();
  const double psiMaxValue = psiMax(largeAreaFraction(m));
  std::string in;
  append(in,
         "# Scene '%s' (seed %llu, %zu grains) in LAMMPS, written by `rubble export-lammps`:\n"
         "# rubble's soft model (docs/PHYSICS.md) in stock LAMMPS; docs/BACKENDS.md, \"LAMMPS\".\n"
         "# Run: lmp -in %s            (more ranks: mpirun -np 4 lmp -in %s)\n"
         "# Then: rubble import THIS_DIR --out RUN   (series, frames: snap, movie, plot, report)\n"
         "variable        quakes index %lld   # quakes after the collapse; lmp -var quakes N\n\n",
         scene.name.c_str(), static_cast<unsigned long long>(scene.init.seed), m.size(),
         kLammpsInput, kLammpsInput, static_cast<long long>(quakes));
  append(in,
         "dimension       2\nunits           si\natom_style      sphere\n"
         "atom_modify     map array\nboundary        s s p\ncomm_modify     vel yes\n"
         "read_data       %s\n"
         "# rubble's grains are discs of mass m* (R/R*)^2 = pi R^2 (m*/pi), R* = 1. read_data "
         "gives a\n"
         "# sphere's mass 4/3 pi R^3 rho even in 2-d (LAMMPS 29Sep2021): set the disc masses.\n"
         "set             group all density/disc %s\n\n",
         kLammpsData, num(scene.grains.massScale / std::numbers::pi).c_str());
  append(in,
         "# Contact law: f_n = k_n delta + gamma v_n (damping velocity: gamma is a force per "
         "speed)%s;\n# Cundall spring k_t with Coulomb mu on that f_n, no tangential dashpot.\n"
         "pair_style      granular\n"
         "pair_coeff      * * hooke %s %s tangential linear_history %s 0.0 %s "
         "damping velocity%s\n\n",
         scene.contact.attractiveDashpot ? "; the dashpot may pull (contact.attractive_dashpot)"
                                         : ", never attractive (limit_damping)",
         num(scene.contact.kn).c_str(), num(scene.contact.gamma).c_str(), num(scene.kt()).c_str(),
         num(scene.contact.mu).c_str(), scene.contact.attractiveDashpot ? "" : " limit_damping");
  append(in,
         "# Central field F_i = -s(t) m_i g r_i / R_ast (paper eq. 1), s = -1 on [N T, N T + "
         "T_S] for N >= 1.\n"
         "variable        g equal %s\nvariable        rast equal %s\n"
         "variable        period equal %s\nvariable        duration equal %s\n"
         "variable        sign equal \"1 - 2*(time >= v_period)*((time - "
         "floor(time/v_period)*v_period) <= v_duration)\"\n"
         "variable        fx atom \"-v_sign*mass*v_g*x/v_rast\"\n"
         "variable        fy atom \"-v_sign*mass*v_g*y/v_rast\"\n"
         "fix             field all addforce v_fx v_fy 0.0\n",
         num(scene.field.g).c_str(), num(world.rAst()).c_str(), num(scene.quake.period).c_str(),
         num(scene.quake.duration).c_str());
  append(in,
         "%s"
         "fix             flat all enforce2d\n"
         "timestep        %s\nneighbor        %s bin\nneigh_modify    delay 0 every 1 "
         "check yes\n\n",
         frozen ? "# J* = inf: plain nve never turns a grain (torques are computed, not used).\n"
                  "fix             move all nve\n"
                : "# J* = 1: a disc's own inertia, J = m R^2 / 2.\n"
                  "fix             move all nve/sphere disc\n",
         num(world.dt()).c_str(), num(scene.soft.skin).c_str());
  append(in,
         "# rubble's series columns at every period end (docs/FORMATS.md): psi, paper eq. 3 "
         "(area weights),\n# Psi = (psi - 1)/(psi_max - 1), eq. 4, psi_max = %s for this "
         "pile's large-area fraction.\n"
         "variable        steps_per_period equal %lld\n"
         "group           large type 2\n"
         "compute         grain all property/atom radius omegaz   # not atom-variable keywords\n"
         "variable        w atom c_grain[1]*c_grain[1]\nvariable        wr atom v_w*sqrt(x*x+y*y)\n"
         "compute         all_w all reduce sum v_wr v_w\n"
         "compute         large_w large reduce sum v_wr v_w\n"
         "variable        psi equal (c_large_w[1]/c_large_w[2])/(c_all_w[1]/c_all_w[2])\n"
         "variable        Psi equal (v_psi-1)/(%s-1)\n"
         "variable        ket atom 0.5*mass*(vx*vx+vy*vy)\n"
         "variable        ker atom 0.25*mass*v_w*c_grain[2]*c_grain[2]\n"
         "compute         ke all reduce sum v_ket v_ker\n"
         "variable        kinetic equal c_ke[1]+c_ke[2]\nvariable        rotational equal "
         "c_ke[2]\n"
         "compute         touching all contact/atom\n"
         "compute         pairs all reduce sum c_touching\n"
         "variable        contacts equal round(c_pairs/2)\n"
         "variable        quake equal round(step/v_steps_per_period)-1\n"
         "variable        t equal time\n"
         "fix             series all print ${steps_per_period} "
         "\"${quake},${t},${psi},${Psi},${kinetic},${rotational},${contacts}\" file %s screen no "
         "title \"quake,time,psi,Psi,kinetic,rotational,contacts\"\n",
         num(psiMaxValue).c_str(), static_cast<long long>(S), num(psiMaxValue).c_str(),
         kLammpsSeries);
  append(in,
         "dump            frames all custom %lld %s id type x y z radius vx vy omegaz\n"
         "dump_modify     frames sort id format float %%.9g\n"
         "thermo_style    custom step time v_Psi v_kinetic v_contacts\n"
         "thermo          ${steps_per_period}\n"
         "run             $(v_steps_per_period*(v_quakes+1))\n",
         static_cast<long long>(S * dumpEvery), kLammpsDump);
  return LammpsDeck{in, dataFile(scene, world)};
}

}  // namespace rubble::sim

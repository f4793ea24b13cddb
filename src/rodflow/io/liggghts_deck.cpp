#include "rodflow/io/liggghts_deck.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "rodflow/common/atomic_output.h"
#include "rodflow/common/error.h"
#include "rodflow/geometry/bump_lattice.h"
#include "rodflow/geometry/clump_template.h"
#include "rodflow/version.h"

namespace rodflow::io {
namespace {

constexpr double kPackingForInsertion = 0.18;  // volume fraction of the insertion region
constexpr double kInsertionFloor = 1.1;        // d above the bottom bumps' centres
constexpr double kTopWallGap = 1.2;            // d above the highest grain centre
constexpr int kPolydisperseTemplates = 5;
constexpr double kRefillInterval = 0.02;  // time between insertion passes (grains fall < 0.02 d)
constexpr int kRefills = 8;

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

bool is_prime(long long n) {
  if (n < 2) return false;
  for (long long d = 2; d * d <= n; ++d)
    if (n % d == 0) return false;
  return true;
}

// LIGGGHTS wants prime seeds above 10000 for its random fixes.
long long prime_seed(long long scene_seed, int which) {
  long long n = 10007 + 7919LL * (scene_seed % 100000) + 104729LL * which;
  while (!is_prime(n)) ++n;
  return n;
}

long long steps_for(double time, double dt) { return std::llround(time / dt); }

struct TypeMatrix {  // 4 atom types: 1 grains, 2 bottom bumps, 3 top bumps, 4 flat walls
  double v[4][4];
  std::string text() const {
    std::string out;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) out += " " + num(v[i][j]);
    return out;
  }
};

TypeMatrix uniform(double x) {
  TypeMatrix m;
  for (auto& row : m.v)
    for (double& e : row) e = x;
  return m;
}

void set_pair(TypeMatrix& m, int a, int b, double x) { m.v[a - 1][b - 1] = m.v[b - 1][a - 1] = x; }

}  // namespace

Deck make_liggghts_deck(const scene::Scene& input, const DeckOptions& opt) {
  if (opt.name.empty() || opt.name.find_first_of("/ \t*?") != std::string::npos)
    throw UsageError("deck: the name must be a plain word (got '" + opt.name + "')");
  if (opt.ranks < 1) throw UsageError("deck: --ranks must be >= 1");
  if (input.kind == scene::Kind::kCustom)
    throw UsageError("deck: custom scenes (explicit bodies and walls) are not written as LIGGGHTS decks; use cs, ss or ssh");
  if (input.effective_mass == scene::EffectiveMass::kContactPoint)
    throw UsageError("deck: LIGGGHTS's hooke/stiffness damping uses the translational effective mass; "
                     "the scene's effective_mass = contact_point has no LIGGGHTS equivalent");
  const scene::Scene s = scene::resolve(input);
  const bool clumps = s.aspect_ratio > 1.0;
  const bool periodic_y = s.periodic_y();
  const auto tmpl = geometry::make_clump_template(s.aspect_ratio, s.spheres_per_clump);
  const auto lattice = geometry::make_bump_lattice(s.lx, s.ly, periodic_y);
  const double mp = tmpl.mass;
  const auto np = s.n_particles;
  const double zeta = scene::damping_ratio(s.restitution);
  auto gamman = [&](double meff) { return s.gamman_rate > 0 ? s.gamman_rate : 2.0 * zeta * std::sqrt(s.kn / meff); };
  const double m_bump_top = s.m_tilde * np * mp / static_cast<double>(lattice.x.size());
  const double meff_gg = 0.5 * mp, meff_wall = mp, meff_top = mp * m_bump_top / (mp + m_bump_top);
  // The top wall moves rigidly (aveforce): a grain-top contact is a grain of mass mp against the
  // whole wall M_w, reduced mass mp M_w/(mp + M_w), as in minimal_dem. LIGGGHTS multiplies gamman
  // by the single bump's meff_top, so gamman is scaled to give minimal_dem's damping coefficient
  // (e at the rigid-wall reduced mass, or gamman_rate times it).
  const double wall_mass = s.m_tilde * np * mp, meff_top_rigid = mp * wall_mass / (mp + wall_mass);
  const double gamman_top = gamman(meff_top_rigid) * meff_top_rigid / meff_top;

  TypeMatrix kn = uniform(s.kn), kt = uniform(s.kn * s.kt_over_kn), gammat = uniform(0.0), mu = uniform(s.mu_p);
  TypeMatrix gn = uniform(gamman(meff_gg));
  set_pair(gn, 1, 2, gamman(meff_wall));
  set_pair(gn, 1, 3, gamman_top);
  set_pair(gn, 1, 4, gamman(meff_wall));
  set_pair(mu, 1, 4, s.mu_w);

  const double y_lo = periodic_y ? 0.0 : 0.05, y_hi = periodic_y ? s.ly : s.ly - 0.05;
  // Ranks split the cell along x (processors * 1 1, where the flow is homogeneous); LIGGGHTS
  // inserts no grain within its bounding radius (+ skin) of a subdomain border, so the region is
  // made tall enough for the part of it that can take grains.
  const double band = 0.5 * s.aspect_ratio * (1.0 + s.polydispersity) + s.skin;
  const double usable = std::max(0.05, 1.0 - 2.0 * opt.ranks * band / s.lx);
  const double ins_height = np * tmpl.volume / (kPackingForInsertion * usable * s.lx * (y_hi - y_lo)) + s.aspect_ratio;
  const double ins_top = kInsertionFloor + ins_height;
  const double box_top = ins_top + 2.0;
  const double dt = s.dt;
  const long long settle = steps_for(s.settle_time, dt), prep = steps_for(s.prep_time, dt),
                  run = steps_for(s.run_time, dt), every = std::max(1LL, steps_for(s.output_interval, dt));
  const bool top_wall = s.has_top_wall();
  const double psi = s.psi_deg * geometry::kPi / 180.0, psi_prep = s.psi_prep_deg * geometry::kPi / 180.0;

  Deck deck;
  deck.name = opt.name;
  deck.main_input = "in." + opt.name;
  deck.dump_pattern = "dump." + opt.name + ".*.txt";
  std::ostringstream in;
  in << "# LIGGGHTS 3.8 deck written by rodflow " << kVersion << " for scene '" << opt.name << "' ("
     << scene::to_string(s.kind) << ", R = " << num(s.aspect_ratio) << ", " << tmpl.spheres << " spheres per clump, N_p = "
     << np << ", Lx = " << num(s.lx) << ", Ly = " << num(s.ly) << ")\n"
     << "# units: d = 1, m = 1 (density 6/pi), g = 1; time in sqrt(d/g). Run from this folder:\n#   "
     << "mpirun -np " << opt.ranks << " liggghts -in " << deck.main_input << "\n"
     << "units           lj\natom_style      sphere\natom_modify     map array sort 0 0\n"
     << "boundary        p " << (periodic_y ? "p" : "f") << " f\nnewton          off\n"
     << "communicate     single vel yes\nprocessors      * 1 1\n"
     << "region          box block 0 " << num(s.lx) << " 0 " << num(s.ly) << " -1.0 " << num(box_top) << " units box\n"
     << "create_box      4 box\n"
     << "# atom types: 1 grains, 2 bottom bumps, 3 top bumps, 4 flat walls\n"
     << "neighbor        " << num(s.skin) << " bin\n"
     << "neigh_modify    delay 0 exclude type 2 2 exclude type 3 3 exclude type 2 3\n\n"
     << "# contact law (paper Sec. II): linear spring-dashpot, kn = " << num(s.kn) << ", kt = " << num(s.kt_over_kn)
     << " kn, no tangential damping, Coulomb friction. gamman per type pair gives e = " << num(s.restitution)
     << " at each pair's effective mass:\n#   grain-grain " << num(meff_gg) << ", grain-bottom bump and grain-flat wall "
     << num(meff_wall) << ", grain-top bump " << num(meff_top_rigid) << " (the rigid top wall's reduced mass; gamman scaled by "
     << num(meff_top_rigid / meff_top) << " because LIGGGHTS multiplies it by the bump's meff " << num(meff_top) << ")\n"
     << "fix p_kn all property/global kn peratomtypepair 4" << kn.text() << "\n"
     << "fix p_kt all property/global kt peratomtypepair 4" << kt.text() << "\n"
     << "fix p_gamman all property/global gamman peratomtypepair 4" << gn.text() << "\n"
     << "fix p_gammat all property/global gammat peratomtypepair 4" << gammat.text() << "\n"
     << "fix p_mu all property/global coefficientFriction peratomtypepair 4" << mu.text() << "\n"
     << "pair_style      gran model hooke/stiffness tangential history absolute_damping off tangential_damping off "
        "limitForce off\npair_coeff      * *\n"
     << "timestep        " << num(dt) << "\n\n"
     << "fix grav all gravity 1.0 vector 0.0 0.0 -1.0\n";
  const std::string wall_model = "absolute_damping off tangential_damping off limitForce off";
  if (s.has_sidewalls()) {
    in << "# flat frictional sidewalls (mu_w = " << num(s.mu_w) << "); model keywords must follow `primitive`\n"
       << "fix side_lo all wall/gran model hooke/stiffness tangential history primitive type 4 yplane 0.0 " << wall_model << "\n"
       << "fix side_hi all wall/gran model hooke/stiffness tangential history primitive type 4 yplane " << num(s.ly) << " "
       << wall_model << "\n";
  }
  in << "# backstop below the bottom bumps (a d = 1 grain cannot pass the 1.5 d lattice)\n"
     << "fix backstop all wall/gran model hooke/stiffness tangential history primitive type 4 zplane -0.5 " << wall_model
     << "\n\n# bottom bumpy wall: " << lattice.x.size() << " spheres on the 1.5 d triangular lattice, centres at z = 0\n"
     << "include         bottom_wall.in\ngroup           bottom type 2\n"
     << "set             group bottom diameter 1.0 density " << num(geometry::kDensity) << "\n"
     << "fix frz bottom freeze\n"
     << "region ins block 0 " << num(s.lx) << " " << num(y_lo) << " " << num(y_hi) << " " << num(kInsertionFloor) << " "
     << num(ins_top) << " units box\n";

  const int n_templates = s.polydispersity > 0 ? kPolydisperseTemplates : 1;
  std::ostringstream dist;
  for (int k = 0; k < n_templates; ++k) {
    const double f = n_templates == 1 ? 1.0 : 1.0 - s.polydispersity + 2.0 * s.polydispersity * k / (n_templates - 1);
    const long long seed = prime_seed(s.seed, k);
    if (clumps) {
      in << "fix pts" << k << " all particletemplate/multisphere " << seed << " atom_type 1 density constant "
         << num(geometry::kDensity) << " nspheres " << tmpl.spheres << " ntry 1000000 spheres";
      for (int i = 0; i < tmpl.spheres; ++i) in << "  " << num(f * tmpl.offsets[i]) << " 0.0 0.0 " << num(f * tmpl.radii[i]);
      in << " type 1\n";
    } else {
      in << "fix pts" << k << " all particletemplate/sphere " << seed << " atom_type 1 density constant "
         << num(geometry::kDensity) << " radius constant " << num(0.5 * f) << "\n";
    }
    dist << " pts" << k << " " << num(1.0 / n_templates);
  }
  in << "fix pdd all particledistribution/discrete " << prime_seed(s.seed, 11) << " " << n_templates << dist.str() << "\n";
  const long long refill = std::max(1LL, steps_for(kRefillInterval, dt));
  const std::string orientation = s.initial_alignment == scene::Alignment::kAligned ? "template" : "random";
  if (clumps) {
    in << "fix ins all insert/pack seed " << prime_seed(s.seed, 13) << " distributiontemplate pdd vel constant 0. 0. -0.5 "
       << "orientation " << orientation << " insert_every " << refill << " overlapcheck yes all_in yes region ins "
       << "particles_in_region " << np << " ntry_mc 10000\n"
       << "fix integr all multisphere allow_group_and_set yes\n";
  } else {
    in << "group grains type 1\n# inserted atoms join the group of the insertion fix\n"
       << "fix ins grains insert/pack seed " << prime_seed(s.seed, 13) << " distributiontemplate pdd vel constant 0. 0. -0.5 "
       << "insert_every " << refill << " overlapcheck yes all_in yes region ins particles_in_region " << np
       << " ntry_mc 10000\n"
       << "fix integr grains nve/sphere\n";
  }
  // With several MPI ranks LIGGGHTS refuses insertions too close to a subdomain border; the
  // region is topped up every `refill` steps until it holds N_p grains, then the fix is removed.
  in << "thermo_style    custom step time atoms ke\nthermo_modify   norm no lost error flush yes\nthermo          " << refill << "\n"
     << "run             " << kRefills * refill << "\nunfix ins\n";
  if (clumps) in << "group grains type 1\ncompute kems all ke/multisphere\nvariable gke equal c_kems\n";
  else in << "variable gke equal ke(grains)\n";
  in << "variable zmaxg equal bound(grains,zmax)\nvariable ngrains equal count(grains)\n"
     << "print \"rodflow: inserted ${ngrains} grain spheres (expected " << np * tmpl.spheres << ")\"\n"
     << "thermo_style    custom step time atoms v_gke v_zmaxg\nthermo_modify   norm no lost error flush yes\nthermo          " << std::max(1LL, settle / 50 + 1) << "\n"
     << "# ---- stage 1: deposition under gravity for settle_time = " << num(s.settle_time) << " (insertion included)\n"
     << "run             " << std::max(0LL, settle - kRefills * refill) << "\n";

  std::ostringstream top;
  if (top_wall) {
    in << "\n# ---- top bumpy wall " << num(kTopWallGap) << " d above the pile, mass M_w = " << num(s.m_tilde)
       << " M_g (M_g as LIGGGHTS measures it)\n"
       << "variable        ztop equal ${zmaxg}+" << num(kTopWallGap) << "\nvariable        Mgrain equal mass(grains)\n"
       << "include         top_wall.in\ngroup           top type 3\n"
       << "variable        rhotop equal " << num(s.m_tilde) << "*${Mgrain}/(count(top)*PI/6)\n"
       << "set             group top diameter 1.0 density ${rhotop}\n"
       << "print           \"rodflow: M_g = ${Mgrain}, top-wall sphere density ${rhotop}\"\n"
       << "velocity        top set 0.0 0.0 0.0 units box\n";
    if (s.pressure_loaded()) {
      const double force = scene::top_wall_load_force(s);
      const auto bumps = static_cast<double>(lattice.x.size());
      in << "# top wall load: pressure P = " << num(*s.top_wall_pressure) << " m g/d^2, force P Lx Ly = " << num(force)
         << " towards the bed in place of its weight (gravity " << (s.gravity ? "on the grains only" : "off from here on")
         << "); the wall moves rigidly in z: every atom gets the group-mean force minus P Lx Ly / "
         << lattice.x.size() << "\nunfix grav\n";
      if (s.gravity) in << "fix grav grains gravity 1.0 vector 0.0 0.0 -1.0\n";
      in << "fix topave top aveforce NULL NULL " << num(-force / bumps) << "\n"
         << "# f_topave[3]: the grains' force on the wall (before aveforce), averaged over every step of each "
            "output interval\nvariable        ftop equal f_topave[3]\n"
         << "fix topforce all ave/time 1 " << every << " " << every << " v_ftop file top_force." << opt.name << ".txt\n";
    } else {
      in << "# the wall moves rigidly in z: every atom gets the group-mean force\n"
         << "fix topave top aveforce NULL NULL 0.0\n";
    }
    if (s.kind == scene::Kind::kCs) {
      in << "fix topxy top setforce 0.0 0.0 NULL\nfix topint top nve\n"
         << "fix botmove bottom move linear " << num(s.v_tilde) << " 0.0 0.0\n";
    } else {
      in << "fix topmove top move linear " << num(s.v_tilde) << " 0.0 NULL\n";
    }
    in << "variable ztopw equal xcm(top,z)\nvariable vztop equal vcm(top,z)\n";
    for (std::size_t i = 0; i < lattice.x.size(); ++i)
      top << "create_atoms 3 single " << num(lattice.x[i]) << " " << num(lattice.y[i]) << " ${ztop} units box\n";
  }
  if (s.kind == scene::Kind::kSsh) {
    in << "\n# ---- preliminary flow at psi = " << num(s.psi_prep_deg) << " deg for prep_time = " << num(s.prep_time) << "\n"
       << "unfix grav\nfix grav all gravity 1.0 vector " << num(std::sin(psi_prep)) << " 0.0 " << num(-std::cos(psi_prep))
       << "\nrun             " << prep << "\n"
       << "unfix grav\nfix grav all gravity 1.0 vector " << num(std::sin(psi)) << " 0.0 " << num(-std::cos(psi)) << "\n";
  }
  in << "variable vxg equal vcm(grains,x)\n"
     << "thermo_style    custom step time atoms v_gke v_vxg" << (top_wall ? " v_ztopw v_vztop" : "")
     << (s.pressure_loaded() ? " v_ftop" : "") << "\n"
     << "thermo_modify   norm no lost error flush yes\n"
     << "thermo          " << every << "\n";
  if (opt.dumps) {
    in << "dump dmp all custom " << every << " " << deck.dump_pattern << " id type " << (clumps ? "mol " : "")
       << "x y z ix iy iz vx vy vz omegax omegay omegaz fx fy fz radius mass\n"
       << "dump_modify dmp sort id\n"
       << "# ---- driven stage: run_time = " << num(s.run_time) << " (" << run << " steps), a frame every " << every
       << " steps\n";
  } else {
    in << "# ---- driven stage: run_time = " << num(s.run_time) << " (" << run << " steps), no dumps (timing run)\n";
  }
  in << "run             " << run << "\n";

  std::ostringstream bottom;
  for (std::size_t i = 0; i < lattice.x.size(); ++i)
    bottom << "create_atoms 2 single " << num(lattice.x[i]) << " " << num(lattice.y[i]) << " 0.0 units box\n";

  deck.run_command = "mpirun -np " + std::to_string(opt.ranks) + " liggghts -in " + deck.main_input;
  deck.driven_start = std::max(settle, kRefills * refill) + (s.kind == scene::Kind::kSsh ? prep : 0);
  deck.steps = deck.driven_start + run;
  deck.dump_every = every;
  deck.grain_spheres = static_cast<std::int64_t>(np) * tmpl.spheres;
  deck.dt = dt;
  deck.dumps = opt.dumps;
  const double shear_start = s.settle_time + (s.kind == scene::Kind::kSsh ? s.prep_time : 0.0);
  std::ostringstream readme;
  readme << "# LIGGGHTS deck for scene '" << opt.name << "'\n\nWritten by rodflow " << kVersion << ". Run it here with\n\n"
         << "    " << deck.run_command << "\n\n(as root, Open MPI wants `--allow-run-as-root`). The driven stage starts at t = "
         << num(shear_start) << " and writes `" << deck.dump_pattern << "` every " << every << " steps. Import with\n\n"
         << "    rodflow import liggghts " << deck.dump_pattern << " --dt " << num(dt) << " --scene scene.toml -o "
         << opt.name << ".h5\n\nLIGGGHTS estimates clump mass and inertia by Monte Carlo (about 0.05% off the exact "
         << "union); e = " << num(s.restitution) << " holds at each type pair's nominal effective mass (see in." << opt.name
         << ").\n";

  deck.files.push_back({deck.main_input, in.str()});
  deck.files.push_back({"bottom_wall.in", bottom.str()});
  if (top_wall) deck.files.push_back({"top_wall.in", top.str()});
  deck.files.push_back({"scene.toml", scene::to_toml(s)});
  deck.files.push_back({"README.md", readme.str()});
  return deck;
}

std::int64_t Deck::dump_frames() const {
  if (!dumps || dump_every < 1) return 0;
  const std::int64_t first = (driven_start + dump_every - 1) / dump_every, last = steps / dump_every;
  return std::max<std::int64_t>(0, last - first + 1);
}

void write_deck(const Deck& deck, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  for (const auto& [name, text] : deck.files) write_text_atomically(dir / name, text);
}

}  // namespace rodflow::io

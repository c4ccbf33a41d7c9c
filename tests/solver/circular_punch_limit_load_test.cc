// Limit load of a rigid circular punch on a weightless Tresca soil (phi -> 0,
// no dilatancy, cohesion c), axisymmetric, pushed slowly into the surface.
// Oracles: the exact limit pressures of slip-line theory, 5.69 c for a
// smooth punch (Shield 1955) and 6.05 c for a rough one (Eason & Shield
// 1960). The punch is the set of surface nodes at r <= a driven downwards;
// smooth leaves their radial motion free, rough drives it to zero too.
//
// Model choices and what they cost in accuracy:
// - Tresca as Mohr-Coulomb with phi = 1e-3 deg (the materials library needs
//   phi > 0): the limit pressure grows with phi like Prandtl's strip factor
//   N_c = (pi + 2) + 11.2 phi + O(phi^2), i.e. by 4e-5 relative here.
// - Quasi-static: the push ramps up smoothly over 5 P-wave transits of the
//   domain and lasts 20; the soil's kinetic energy is checked to stay below
//   1 % of the plastic work, so inertia does not inflate the reaction.
// - A finite domain (6 a wide and deep, roller side, fixed bottom) encloses
//   the plastic zone (r < 2.1 a, depth < 1.3 a in these runs); rigid far
//   boundaries stiffen the elastic response only, not the limit load.
// - Shield's value is a small-deformation (rigid-plastic) limit, while the
//   engine is updated Lagrangian: the punch embeds and the soil beside it
//   heaves as it settles. A rigidity E / c = 1e6 makes the soil collapse at
//   a settlement of ~1e-4 a and the run stops at 4e-4 a. With E / c = 1e5 and
//   ten times the settlement the limit came out 1.5 % higher (a/8 mesh), so
//   the change of geometry adds about 0.15 % here.

#include "materials/mohr_coulomb_parameters.h"
#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <deal.II/base/point.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>
#include <map>
#include <utility>
#include <vector>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;

  constexpr double punch_radius = 0.1;               // m
  constexpr double domain_size = 6.0 * punch_radius; // m, width and depth
  constexpr double cohesion = 20.0;                  // Pa: rigidity E / c = 1e6
  constexpr double final_settlement = 4e-4 * punch_radius;
  constexpr double shield_smooth = 5.69, eason_shield_rough = 6.05;

  penetrator::materials::MohrCoulombParameters tresca_soil()
  {
    penetrator::materials::MohrCoulombParameters soil;
    soil.youngs_modulus = support::youngs_modulus;
    soil.poissons_ratio = support::poissons_ratio;
    soil.cohesion = cohesion;
    soil.friction_angle = 1e-3 * M_PI / 180.0;
    soil.dilatancy_angle = 0.0;
    return soil;
  }

  /**
   * Cell sizes over `length`: from `first`, growing by `ratio` per cell up to
   * `largest`, scaled so that they fill `length` exactly.
   */
  std::vector<double> growing_steps(const double length, const double first, const double largest,
                                    const double ratio)
  {
    std::vector<double> steps;
    double covered = 0.0;
    for (double size = first; covered < length; size = std::min(size * ratio, largest))
      {
        steps.push_back(size);
        covered += size;
      }
    for (double &size : steps)
      size *= length / covered;
    return steps;
  }

  struct PunchMesh
  {
    std::vector<double> radial, vertical;
  };

  /**
   * Cells of size a / bulk_cells_per_radius over the region of Shield's
   * mechanism (3 a), four times finer at the punch edge (r = a, z = 0), the
   * stress singularity. The driven nodes load the soil up to about a third
   * of an edge cell beyond r = a, which inflates p = F / (pi a^2) by about
   * 2 h_edge / (3 a): 8 % with uniform a / 8 cells, 2 % with these.
   */
  PunchMesh punch_mesh(const unsigned int bulk_cells_per_radius)
  {
    const double a = punch_radius, bulk = a / bulk_cells_per_radius, edge = bulk / 4.0;
    const double grading = 1.2, far_grading = 1.25, fine_extent = 3.0 * a;
    PunchMesh mesh;
    // Radially: fine toward r = a from both sides, bulk size up to 3 a, then coarsening.
    const std::vector<double> inside = growing_steps(a, edge, bulk, grading);
    mesh.radial.assign(inside.rbegin(), inside.rend());
    for (const double size : growing_steps(fine_extent - a, edge, bulk, grading))
      mesh.radial.push_back(size);
    for (const double size : growing_steps(domain_size - fine_extent, bulk, domain_size, far_grading))
      mesh.radial.push_back(size);
    // Vertically (listed from the bottom up): fine toward the surface.
    std::vector<double> depth = growing_steps(fine_extent, edge, bulk, grading);
    for (const double size : growing_steps(domain_size - fine_extent, bulk, domain_size, far_grading))
      depth.push_back(size);
    mesh.vertical.assign(depth.rbegin(), depth.rend());
    return mesh;
  }

  struct PunchResult
  {
    double limit_pressure_over_c;
    /// Mean pressure over the last 40 % of the settlement over the limit pressure: 1 on a plateau.
    double plateau_ratio;
    /// Largest kinetic energy over the plastic work so far, during the last 40 % of the settlement.
    double kinetic_over_plastic_work;
    /// Work of the nodal forces neither stored elastically nor dissipated plastically, over the plastic work.
    double unaccounted_work_fraction;
  };

  PunchResult push_punch(const unsigned int bulk_cells_per_radius, const bool rough,
                         const bool mean_dilatation)
  {
    const PunchMesh steps = punch_mesh(bulk_cells_per_radius);
    Triangulation<2> mesh;
    GridGenerator::subdivided_hyper_rectangle(mesh, {steps.radial, steps.vertical},
                                              Point<2>(0.0, -domain_size), Point<2>(domain_size, 0.0), true);
    ExplicitDynamicsParameters parameters = support::undamped_parameters();
    parameters.mean_dilatation = mean_dilatation;
    parameters.fixed_boundary_ids = {support::boundary::bottom};
    parameters.roller_boundary_ids = {support::boundary::outer};
    ExplicitDynamics<2> engine(mesh, parameters, tresca_soil());

    const double transit = domain_size / support::p_wave_speed();
    const double ramp = 5.0 * transit, duration = 20.0 * transit;
    // (1 - cos) ramp to a constant speed: the settlement is speed * (duration - ramp / 2).
    const double speed = final_settlement / (duration - 0.5 * ramp);
    const auto punch_velocity = [&](const double t) {
      return t < ramp ? -0.5 * speed * (1.0 - std::cos(M_PI * t / ramp)) : -speed;
    };
    const auto under_punch = [](const Point<2> &x) {
      return std::abs(x[1]) < 1e-12 && x[0] <= punch_radius * (1.0 + 1e-9);
    };
    engine.prescribe_velocity(under_punch, 1, punch_velocity);
    if (rough)
      engine.prescribe_velocity(under_punch, 0, [](double) { return 0.0; });

    const double area = M_PI * punch_radius * punch_radius;
    double settlement = 0.0, late_sum = 0.0, late_time = 0.0, final_sum = 0.0, final_time = 0.0;
    double kinetic_fraction = 0.0;
    std::printf("%s punch, bulk cells a/%u, mean dilatation %s, %u cells\n  settlement/a  p/c\n",
                rough ? "rough" : "smooth", bulk_cells_per_radius, mean_dilatation ? "on" : "off",
                mesh.n_active_cells());
    // Most of the curve is the plateau: the elastic settlement at the limit is only ~1e-5 a.
    const std::array<double, 9> report_at = {{0.01, 0.02, 0.05, 0.1, 0.2, 0.4, 0.6, 0.8, 1.0}};
    unsigned int next_report = 0;
    while (engine.time() < duration)
      {
        const double dt = std::min(engine.stable_time_step(), duration - engine.time());
        // The engine moves the punch nodes by exactly this midpoint velocity.
        settlement -= punch_velocity(engine.time() + 0.5 * dt) * dt;
        engine.advance(dt);
        const double pressure = -engine.drive_reaction(1) / area / cohesion;
        if (settlement >= 0.6 * final_settlement)
          {
            late_sum += pressure * dt;
            late_time += dt;
            const EnergyBalance energy = engine.energy_balance();
            kinetic_fraction = std::max(kinetic_fraction, energy.kinetic / energy.plastic_dissipation);
          }
        // The last two transits average out the elastic ringing the ramp left (about +-0.5 % of the load).
        if (engine.time() >= duration - 2.0 * transit)
          {
            final_sum += pressure * dt;
            final_time += dt;
          }
        if (next_report < report_at.size() &&
            settlement >= report_at[next_report] * final_settlement * (1.0 - 1e-9))
          {
            std::printf("  %.2e  %.3f\n", settlement / punch_radius, pressure);
            ++next_report;
          }
      }
    const EnergyBalance energy = engine.energy_balance();
    const PunchResult result{final_sum / final_time, late_sum / late_time / (final_sum / final_time),
                             kinetic_fraction,
                             energy.unattributed_internal_work() / energy.plastic_dissipation};
    std::printf("  limit p/c = %.4f, plateau ratio %.4f, kinetic / plastic work <= %.1e, unaccounted work "
                "%.1e, %u steps\n",
                result.limit_pressure_over_c, result.plateau_ratio, result.kinetic_over_plastic_work,
                result.unaccounted_work_fraction, engine.step_number());
    return result;
  }

  /// The runs of the default tests, each done once however many tests use it.
  const PunchResult &punch_result(const unsigned int bulk_cells_per_radius, const bool rough)
  {
    static std::map<std::pair<unsigned int, bool>, PunchResult> done;
    const auto key = std::make_pair(bulk_cells_per_radius, rough);
    if (done.count(key) == 0)
      done.emplace(key, push_punch(bulk_cells_per_radius, rough, true));
    return done.at(key);
  }

  constexpr std::array<unsigned int, 2> meshes = {{4, 8}};

  void expect_converging_to(const double exact, const bool rough)
  {
    std::vector<double> errors;
    for (const unsigned int n : meshes)
      {
        const PunchResult &result = punch_result(n, rough);
        errors.push_back(std::abs(result.limit_pressure_over_c / exact - 1.0));
        // Quasi-static: inertia would add to the reaction.
        EXPECT_LT(result.kinetic_over_plastic_work, 0.01);
        // The ringing moves the two averages by well under 1 %; a load still
        // rising (as with locking elements, 2-3 % over this window) does not pass.
        EXPECT_NEAR(result.plateau_ratio, 1.0, 0.01);
        // Conservation of energy: the work of the nodal forces is the elastic
        // plus the plastic work at the points only if the forces are the
        // transpose of the mean-dilatation strain operator (measured <= 7e-8
        // of the plastic work; forces with each point's own pressure leave
        // 0.7-4.5e-6, without changing the limit load visibly).
        EXPECT_LT(std::abs(result.unaccounted_work_fraction), 3e-7);
      }
    // Measured errors (smooth, rough): +5.7 %, +6.8 % at a/4 and +3.4 %,
    // +3.9 % at a/8, converging from above like a kinematic bound; 5 % is the
    // issue's tolerance and the finest mesh here meets it with margin.
    for (unsigned int k = 1; k < errors.size(); ++k)
      EXPECT_LT(errors[k], errors[k - 1]) << "bulk cells a/" << meshes[k];
    EXPECT_LT(errors.back(), 0.05);
  }
} // namespace

TEST(CircularPunchLimitLoad, SmoothPunchApproachesShield)
{
  expect_converging_to(shield_smooth, false);
}

TEST(CircularPunchLimitLoad, RoughPunchApproachesEasonShield)
{
  expect_converging_to(eason_shield_rough, true);
}

// The 5 % above would pass a rough punch whose radial drive did nothing (the
// smooth value is within 3 % of 6.05): the ratio of the two on one mesh is
// the check of the two-component drive. Discretisation errors largely cancel
// in it (measured 1.069 at a/8 against 6.05 / 5.69 = 1.063).
TEST(CircularPunchLimitLoad, RoughOverSmoothMatchesSlipLineRatio)
{
  const unsigned int finest = meshes.back();
  EXPECT_NEAR(punch_result(finest, true).limit_pressure_over_c /
                  punch_result(finest, false).limit_pressure_over_c,
              eason_shield_rough / shield_smooth, 0.02);
}

// Convergence one level further and the locking that mean dilatation removes
// (the same meshes with full integration of the volumetric part).
TEST(CircularPunchLimitLoad, DISABLED_StudyFinerMeshAndLocking)
{
  for (const bool rough : {false, true})
    for (const bool mean_dilatation : {true, false})
      for (const unsigned int n : {4U, 8U, 16U})
        push_punch(n, rough, mean_dilatation);
}

// The contact's checkpoint: an impact of the reference nose (friction, guide
// rod, weight) saved in the middle of its penetration, when nodes stick and
// slip on the nose, and loaded into a contact and engine made anew, goes on
// bit for bit like the run that never stopped. Oracle: the uninterrupted run;
// the comparison is == on the whole saved states, so any field left out of
// the checkpoint that matters for the next steps shows.

#include "geometry/soil_mesh.h"
#include "solver/explicit_dynamics.h"
#include "solver/penetrator_contact.h"
#include "tests/solver/contact_test_support.h"

#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>
#include <sstream>
#include <string>

namespace
{
  using namespace dealii;
  using namespace penetrator;
  using namespace penetrator::solver;
  namespace impact = penetrator::solver::testing::nose_impact;

  constexpr double impact_speed = 2.0; ///< m/s
  constexpr unsigned int steps_before_checkpoint = 600, steps_after_checkpoint = 600;

  std::string saved_engine(const impact::Setup &setup)
  {
    std::ostringstream out;
    setup.engine.save_state(out);
    return out.str();
  }

  std::string saved_contact(const impact::Setup &setup)
  {
    std::ostringstream out;
    setup.contact.save_state(out);
    return out.str();
  }

  void advance(impact::Setup &setup, const unsigned int steps)
  {
    for (unsigned int n = 0; n < steps; ++n)
      setup.engine.advance();
  }

  struct ContactCheckpoint : public ::testing::Test
  {
    ContactCheckpoint() { geometry::create_triangulation(impact::soil_mesh(), mesh); }
    Triangulation<2> mesh;
  };
} // namespace

TEST_F(ContactCheckpoint, ContinuationIsBitForBit)
{
  impact::Setup uninterrupted(mesh, MPI_COMM_SELF, impact_speed);
  advance(uninterrupted, steps_before_checkpoint);
  // The checkpoint must hold a contact history to carry: nodes on the nose, friction at work.
  ASSERT_GT(uninterrupted.contact.n_active_contact_nodes(), 3u);
  ASSERT_GT(uninterrupted.contact.energies().friction_dissipation, 0.0);
  ASSERT_LT(uninterrupted.contact.axial_velocity(), 0.0);
  const std::string engine_state = saved_engine(uninterrupted);
  const std::string contact_state = saved_contact(uninterrupted);
  advance(uninterrupted, steps_after_checkpoint);

  // Made anew, as a resumed run makes it: another initial state, which the load replaces.
  impact::Setup resumed(mesh, MPI_COMM_SELF, 0.0, 0.01);
  {
    std::istringstream engine_in(engine_state), contact_in(contact_state);
    resumed.engine.load_state(engine_in);
    resumed.contact.load_state(contact_in);
  }
  EXPECT_EQ(saved_contact(resumed), contact_state);
  advance(resumed, steps_after_checkpoint);

  EXPECT_EQ(resumed.contact.tip_height(), uninterrupted.contact.tip_height());
  EXPECT_EQ(resumed.contact.axial_velocity(), uninterrupted.contact.axial_velocity());
  EXPECT_EQ(resumed.contact.axial_contact_force(), uninterrupted.contact.axial_contact_force());
  EXPECT_EQ(resumed.contact.energies().friction_dissipation,
            uninterrupted.contact.energies().friction_dissipation);
  EXPECT_TRUE(saved_engine(resumed) == saved_engine(uninterrupted)) << "the soil's states differ";
  EXPECT_TRUE(saved_contact(resumed) == saved_contact(uninterrupted)) << "the contact's states differ";
}

// The contact's state is needed: with the engine alone loaded and a contact
// made anew on it with the body's exact state, the nodes' histories
// (tangential springs, previous forces, penalties) start afresh and the run
// departs from the uninterrupted one. Shows that the comparison above can fail.
TEST_F(ContactCheckpoint, WithoutTheContactStateTheRunDeparts)
{
  impact::Setup uninterrupted(mesh, MPI_COMM_SELF, impact_speed);
  advance(uninterrupted, steps_before_checkpoint);
  const std::string engine_state = saved_engine(uninterrupted);
  const RigidBodyState<2> body = uninterrupted.contact.body_state();
  advance(uninterrupted, steps_after_checkpoint);

  const geometry::PenetratorBoundaryMesh<2> meridian =
      geometry::mesh_penetrator_meridian(impact::shape(), 0.001);
  const geometry::RigidSurface<2> surface(meridian);
  ExplicitDynamics<2> engine(mesh, impact::engine_parameters(), materials::MohrCoulombParameters());
  ContactParameters lenient;
  lenient.initial_penetration_tolerance = 0.01; // the soil in contact lies inside by its penalty penetration
  PenetratorContact<2> contact(engine, MPI_COMM_SELF, surface, impact::guide_rod_radius, lenient,
                               impact::interface_friction_angle,
                               impact::engine_parameters().cfl_safety_factor, impact::penetrator(), body);
  {
    std::istringstream engine_in(engine_state);
    engine.load_state(engine_in);
  }
  contact.update_penalty();
  for (unsigned int n = 0; n < steps_after_checkpoint; ++n)
    engine.advance();
  EXPECT_NE(contact.tip_height(), uninterrupted.contact.tip_height());
  std::ostringstream engine_out;
  engine.save_state(engine_out);
  EXPECT_FALSE(engine_out.str() == saved_engine(uninterrupted));
}

TEST_F(ContactCheckpoint, RefusesOtherSetupsAndDamagedStates)
{
  impact::Setup original(mesh, MPI_COMM_SELF, impact_speed);
  advance(original, 50);
  const std::string state = saved_contact(original);

  // Another penetrator mass: the same soil, another body.
  {
    const geometry::PenetratorBoundaryMesh<2> meridian =
        geometry::mesh_penetrator_meridian(impact::shape(), 0.001);
    const geometry::RigidSurface<2> surface(meridian);
    ExplicitDynamics<2> engine(mesh, impact::engine_parameters(), materials::MohrCoulombParameters());
    RigidBody<2> heavier = impact::penetrator();
    heavier.mass *= 2.0;
    PenetratorContact<2> contact(engine, MPI_COMM_SELF, surface, impact::guide_rod_radius,
                                 ContactParameters(), impact::interface_friction_angle, 0.5, heavier,
                                 RigidBodyState<2>());
    std::istringstream in(state);
    try
      {
        contact.load_state(in);
        FAIL() << "a state of another body was loaded";
      }
    catch (const std::invalid_argument &error)
      {
        EXPECT_NE(std::string(error.what()).find("another setup"), std::string::npos) << error.what();
      }
  }

  impact::Setup target(mesh, MPI_COMM_SELF, impact_speed);
  const std::string unchanged = saved_contact(target);
  std::string truncated = state.substr(0, state.size() / 2), corrupted = state;
  corrupted[corrupted.size() / 2] ^= 0x10;
  for (const std::string *damaged : {&truncated, &corrupted})
    {
      std::istringstream in(*damaged);
      EXPECT_THROW(target.contact.load_state(in), std::invalid_argument);
      EXPECT_EQ(saved_contact(target), unchanged) << "a refused state changed the contact";
    }
}

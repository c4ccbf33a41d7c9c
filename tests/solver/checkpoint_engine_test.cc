// Exact continuation from a saved engine state, and refusal of states that do
// not belong to the engine. Oracle of the continuation: the uninterrupted run
// itself; an engine built anew, given its loads again and loaded, performs the
// same operations on the same numbers, so every observed value and the state
// saved at the end must be identical (==). Leaving out any part of the state
// (an acceleration, a previous-step force, the previous time step, a pending
// energy, a material state) changes the continuation.

#include "solver/explicit_dynamics.h"
#include "tests/solver/checkpoint_test_support.h"

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>
#include <sstream>
#include <string>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  using namespace penetrator::solver::testing::checkpoint;
  namespace boundary = penetrator::solver::testing::boundary;

  constexpr unsigned int cells_2d = 16, cells_3d = 4;

  void make_block(Triangulation<2> &mesh, const unsigned int radial_cells = cells_2d,
                  const double radius = width)
  {
    GridGenerator::subdivided_hyper_rectangle(mesh, {radial_cells, cells_2d}, Point<2>(0.0, -depth),
                                              Point<2>(radius, 0.0), true);
  }

  void make_block(Triangulation<3> &mesh)
  {
    GridGenerator::subdivided_hyper_rectangle(mesh, {cells_3d, cells_3d, cells_3d},
                                              Point<3>(0.0, 0.0, -depth), Point<3>(width, width, 0.0), true);
  }

  ExplicitDynamicsParameters parameters_2d()
  {
    return parameters({}, {boundary::outer, boundary::bottom});
  }

  /// 3D quarter block: rollers on the symmetry planes x = 0 and y = 0, dashpots on the far faces.
  ExplicitDynamicsParameters parameters_3d()
  {
    return parameters({0, 2}, {1, 3, 4});
  }

  template <int dim>
  void expect_bit_for_bit_continuation(const ExplicitDynamicsParameters &engine_parameters,
                                       const unsigned int steps_before, const unsigned int steps_after,
                                       const unsigned int cells)
  {
    Triangulation<dim> mesh;
    make_block(mesh);
    ExplicitDynamics<dim> uninterrupted(mesh, engine_parameters, soil());
    install_loads(uninterrupted);
    start(uninterrupted);
    for (unsigned int n = 0; n < steps_before; ++n)
      uninterrupted.advance();
    expect_all_state_active(uninterrupted);
    const std::string checkpoint = saved(uninterrupted);
    for (unsigned int n = 0; n < steps_after; ++n)
      uninterrupted.advance();

    Triangulation<dim> new_mesh;
    make_block(new_mesh);
    ExplicitDynamics<dim> resumed(new_mesh, engine_parameters, soil());
    install_loads(resumed);
    std::istringstream in(checkpoint);
    resumed.load_state(in);
    EXPECT_EQ(resumed.step_number(), steps_before);
    for (unsigned int n = 0; n < steps_after; ++n)
      resumed.advance();
    expect_identical(observe(uninterrupted, cells), observe(resumed, cells));
  }

  /// The state after a few steps of the 2D scenario, and the engine that wrote it.
  std::string checkpoint_2d()
  {
    Triangulation<2> mesh;
    make_block(mesh);
    ExplicitDynamics<2> engine(mesh, parameters_2d(), soil());
    install_loads(engine);
    start(engine);
    for (unsigned int n = 0; n < 20; ++n)
      engine.advance();
    return saved(engine);
  }

  /// Loads `checkpoint` into a fresh engine and expects it refused with a message containing `reason`.
  template <int dim>
  void expect_refused(ExplicitDynamics<dim> &engine, const std::string &checkpoint, const std::string &reason)
  {
    const std::string before = saved(engine);
    std::istringstream in(checkpoint);
    try
      {
        engine.load_state(in);
        ADD_FAILURE() << "a state was loaded that should have been refused for: " << reason;
      }
    catch (const std::invalid_argument &error)
      {
        EXPECT_NE(std::string(error.what()).find(reason), std::string::npos) << error.what();
      }
    EXPECT_TRUE(saved(engine) == before) << "a refused load changed the engine";
  }
} // namespace

TEST(EngineCheckpoint, AxisymmetricContinuationIsBitForBit)
{
  expect_bit_for_bit_continuation<2>(parameters_2d(), 150, 100, cells_2d);
}

TEST(EngineCheckpoint, ThreeDimensionalContinuationIsBitForBit)
{
  expect_bit_for_bit_continuation<3>(parameters_3d(), 60, 40, cells_3d);
}

TEST(EngineCheckpoint, RefusesStatesOfOtherMeshesAndSetups)
{
  const std::string checkpoint = checkpoint_2d();
  {
    Triangulation<2> mesh;
    make_block(mesh, cells_2d - 1);
    ExplicitDynamics<2> engine(mesh, parameters_2d(), soil());
    install_loads(engine);
    expect_refused(engine, checkpoint, "degrees of freedom");
  }
  {
    Triangulation<2> mesh;
    make_block(mesh, cells_2d, 1.01 * width);
    ExplicitDynamics<2> engine(mesh, parameters_2d(), soil());
    install_loads(engine);
    expect_refused(engine, checkpoint, "another mesh");
  }
  Triangulation<2> mesh;
  make_block(mesh);
  {
    ExplicitDynamicsParameters denser = parameters_2d();
    denser.density *= 1.01;
    ExplicitDynamics<2> engine(mesh, denser, soil());
    install_loads(engine);
    expect_refused(engine, checkpoint, "other engine or soil parameters");
  }
  {
    ExplicitDynamics<2> engine(mesh, parameters_2d(), soil());
    expect_refused(engine, checkpoint, "install them before load_state()");
  }
  {
    Triangulation<3> block;
    make_block(block);
    ExplicitDynamics<3> engine(block, parameters_3d(), soil());
    install_loads(engine);
    expect_refused(engine, checkpoint, "written by a 2D engine");
  }
}

TEST(EngineCheckpoint, RefusesForeignTruncatedAndCorruptedFiles)
{
  const std::string checkpoint = checkpoint_2d();
  Triangulation<2> mesh;
  make_block(mesh);
  ExplicitDynamics<2> engine(mesh, parameters_2d(), soil());
  install_loads(engine);

  expect_refused(engine, "displacement,velocity\n", "not a penetrator explicit engine state");
  expect_refused(engine, checkpoint.substr(0, checkpoint.size() - 100), "truncated");
  std::string corrupted = checkpoint;
  corrupted[corrupted.size() / 2] ^= 0x10;
  expect_refused(engine, corrupted, "corrupted");
  // The version follows the tag: its length (8 bytes) and its characters.
  std::string other_version = checkpoint;
  other_version[sizeof(std::uint64_t) + std::string("penetrator explicit engine state").size()] = 99;
  expect_refused(engine, other_version, "format version 99");

  std::istringstream in(checkpoint);
  engine.load_state(in);
  EXPECT_EQ(engine.step_number(), 20U);
}

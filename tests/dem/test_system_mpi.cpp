// The distributed DEM (dem/decomposition, dem/particle_exchange, DemSystem::distribute) against
// the same system on one rank, run under mpirun -n 2 and -n 4: a moving bed of spheres and
// spheroid clumps in a box periodic in x and y on a floor, whose particles cross rank boundaries
// while in contact, so that ghosts, migration and contact histories that move with their pair are
// all exercised. Issue 6: the same trajectories on 1, 2 and 4 ranks to rounding.
#include <gtest/gtest.h>
#include <mpi.h>
#include <petscdmda.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "core/error.hpp"
#include "core/shapes/primitives.hpp"
#include "dem/dem_output.hpp"
#include "dem/system.hpp"
#include "dem/wall.hpp"

namespace shapeflow::dem {
namespace {

constexpr double radius = 1e-3;

Domain bed_domain() {
  return {Vec3(0, 0, 0), Vec3(0.024, 0.016, 0.02), {true, true, false}};
}

// Spheres on a lattice 2.05 radii apart in the lowest three layers, the first on the floor,
// spheroid clumps (d_eq 2.4 mm, aspect ratio 2.5, 6 spheres) above; all moving at 1 m/s along x
// with a deterministic scatter of +-0.3 m/s, so that they collide at once and keep colliding.
std::unique_ptr<DemSystem> make_bed() {
  std::vector<ParticleType> types{
      make_particle_type("bead", Sphere(radius), 1, 2500.0, 0),
      make_particle_type("rod", Spheroid::from_d_eq(2.4e-3, 2.5), 6, 2500.0, 0)};
  const Domain domain = bed_domain();
  const Material glass{
      .youngs_modulus = 5e9, .poisson_ratio = 0.25, .restitution = 0.6, .friction = 0.4};
  DemSettings settings;
  settings.time_step = 1e-6;
  settings.gravity = Vec3(0, 0, -9.81);
  auto system = std::make_unique<DemSystem>(
      types, std::vector<Material>{glass},
      box_walls(domain.lower, domain.upper, domain.periodic, 0), domain,
      make_normal_model("hertz_damped"), make_rotation_integrator("seelen_2016"), settings);
  auto scatter = [](long n, int k) {  // in [-1, 1), the same on every rank
    return std::fmod(std::sin(12.9898 * double(n) + 78.233 * k) * 43758.5453, 1.0);
  };
  long id = 0;
  const double spacing = 2.05 * radius;
  for (int layer = 0; layer < 3; ++layer)
    for (int j = 0; j < 7; ++j)
      for (int i = 0; i < 11; ++i, ++id) {
        // The lowest layer rests on the floor (a sustained, sliding contact each).
        const Vec3 x(spacing * (i + 0.5), spacing * (j + 0.5),
                     layer == 0 ? radius - 1e-7 : radius * 1.02 + spacing * layer);
        const Vec3 v(1.0 + 0.3 * scatter(id, 0), 0.3 * scatter(id, 1),
                     layer == 0 ? 0.0 : 0.3 * scatter(id, 2));
        system->particles.add(id, 0, x, v);
      }
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i, ++id) {
      const Vec3 x(0.006 * (i + 0.5), 0.005 * (j + 0.5), 0.0105 + 0.001 * ((i + j) % 2));
      const Quat q = Quat(Eigen::AngleAxisd(1.2 * scatter(id, 3), Vec3::UnitX()) *
                          Eigen::AngleAxisd(0.8 * scatter(id, 4), Vec3::UnitY()));
      system->particles.add(id, 1, x, Vec3(1.0, 0.3 * scatter(id, 1), -0.5), q,
                            Vec3(300 * scatter(id, 5), 200 * scatter(id, 6), 0));
    }
  return system;
}

struct Snapshot {
  Vec3 position, velocity, omega;
  Quat orientation;
};

// Every rank's particles, by id, on rank 0.
std::map<long, Snapshot> gather(const DemSystem& s) {
  std::vector<double> mine;
  for (std::size_t p = 0; p < s.particles.size(); ++p) {
    const Vec3 &x = s.particles.position[p], &v = s.particles.velocity[p],
               &w = s.particles.omega_body[p];
    const Quat& q = s.particles.orientation[p];
    mine.insert(mine.end(), {double(s.particles.id[p]), x.x(), x.y(), x.z(), v.x(), v.y(), v.z(),
                             w.x(), w.y(), w.z(), q.w(), q.x(), q.y(), q.z()});
  }
  int size, rank;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  int count = int(mine.size());
  std::vector<int> counts(size), offsets(size, 0);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  for (int r = 1; r < size; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<double> all(rank == 0 ? std::size_t(offsets.back() + counts.back()) : 0);
  MPI_Gatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE,
              0, MPI_COMM_WORLD);
  std::map<long, Snapshot> out;
  for (std::size_t k = 0; k + 13 < all.size() + 1 && rank == 0; k += 14)
    out[long(all[k])] = {{all[k + 1], all[k + 2], all[k + 3]},
                         {all[k + 4], all[k + 5], all[k + 6]},
                         {all[k + 7], all[k + 8], all[k + 9]},
                         Quat(all[k + 10], all[k + 11], all[k + 12], all[k + 13])};
  return out;
}

std::map<long, Snapshot> gather_serial(const DemSystem& s) {
  std::map<long, Snapshot> out;
  for (std::size_t p = 0; p < s.particles.size(); ++p)
    out[long(s.particles.id[p])] = {s.particles.position[p], s.particles.velocity[p],
                                    s.particles.omega_body[p], s.particles.orientation[p]};
  return out;
}

int world_rank() {
  int rank;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

// Two equal spheres of radius `radius` whose centres are 1.2 radii apart along the body x axis
// (mass properties of the two spheres, the overlap ignored: the test compares runs, not physics).
ParticleType dumbbell() {
  ParticleType t = make_particle_type("dumbbell", Sphere(radius), 1, 2500.0, 0);
  const double a = 0.6 * radius, m = t.mass;
  t.spheres = {{Vec3(-a, 0, 0), radius}, {Vec3(a, 0, 0), radius}};
  t.mass = 2 * m;
  t.inertia = Vec3(0.8 * m * radius * radius, 0.8 * m * radius * radius + 2 * m * a * a,
                   0.8 * m * radius * radius + 2 * m * a * a);
  t.inverse_mass = 1 / t.mass;
  t.inverse_inertia = t.inertia.cwiseInverse();
  t.bounding_radius = a + radius;
  t.is_sphere = false;
  return t;
}

// Stacks of two dumbbells, the lower lying along x on a floor that moves at 0.5 m/s, the upper
// along y cradled on it (four contacts), under gravity tilted along x by less than the friction
// angle (tan = 0.155 < 0.4): nothing can roll, so every contact, with the floor and between the
// dumbbells, holds a loaded tangential spring while the belt carries the stacks across rank
// boundaries. A history lost or reset on migration lets a dumbbell slip.
std::unique_ptr<DemSystem> make_conveyor() {
  const Domain domain{Vec3(0, 0, 0), Vec3(0.024, 0.016, 0.01), {true, true, false}};
  const Material glass{
      .youngs_modulus = 5e9, .poisson_ratio = 0.25, .restitution = 0.6, .friction = 0.4};
  DemSettings settings;
  settings.time_step = 1e-6;
  settings.gravity = Vec3(1.5, 0, -9.7);
  std::vector<Wall> walls = box_walls(domain.lower, domain.upper, domain.periodic, 0);
  const Vec3 belt(0.5, 0, 0);
  for (auto& w : walls)
    if (w.normal.z() > 0.5) w.velocity = belt;
  auto system = std::make_unique<DemSystem>(
      std::vector<ParticleType>{dumbbell()}, std::vector<Material>{glass}, walls, domain,
      make_normal_model("hertz_damped"), make_rotation_integrator("seelen_2016"), settings);
  const double a = 0.6 * radius, touch = 2 * radius - 1e-7;
  const double lift = std::sqrt(touch * touch - 2 * a * a);  // upper above lower centre
  const Quat along_y(Eigen::AngleAxisd(pi / 2, Vec3::UnitZ()));
  long id = 0;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) {
      const Vec3 lower(0.006 * i + 0.001, 0.005 * (j + 0.5), radius - 1e-8);
      system->particles.add(id++, 0, lower, belt);
      system->particles.add(id++, 0, lower + Vec3(0, 0, lift), belt, along_y);
    }
  return system;
}

TEST(Decomposition, SlabsAlongXFindOwnersNeighboursAndPeriodicImages) {
  int size;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const Domain domain{Vec3(0, 0, 0), Vec3(1, 1, 1), {true, false, false}};
  std::vector<double> x_cuts;
  for (int r = 0; r <= size; ++r) x_cuts.push_back(double(r) / size);
  const Decomposition d(MPI_COMM_WORLD, domain, {{x_cuts, {0.0, 1.0}, {0.0, 1.0}}});
  const int rank = world_rank();
  EXPECT_TRUE(d.split(0));
  EXPECT_FALSE(d.split(1));
  EXPECT_DOUBLE_EQ(d.lower(0), double(rank) / size);
  EXPECT_DOUBLE_EQ(d.narrowest(), 1.0 / size);
  // The owner of a point, also of one outside the periodic box (its image inside).
  EXPECT_EQ(d.rank_of(Vec3((size - 0.5) / size, 0.5, 0.5)), size - 1);
  EXPECT_EQ(d.rank_of(Vec3(-0.25 / size, 0.5, 0.5)), size - 1);
  EXPECT_EQ(d.rank_of(Vec3(1.0 + 0.25 / size, 0.5, 0.5)), 0);
  // Neighbours wrap around the periodic x; none along the walled y.
  EXPECT_EQ(d.neighbour(0, 1), (rank + 1) % size);
  EXPECT_EQ(d.neighbour(0, -1), (rank + size - 1) % size);
  EXPECT_EQ(d.neighbour(1, 1), -1);
  // Crossing the periodic end from the last rank shifts by -L; from the first by +L.
  EXPECT_DOUBLE_EQ(d.periodic_shift(0, 1), rank == size - 1 ? -1.0 : 0.0);
  EXPECT_DOUBLE_EQ(d.periodic_shift(0, -1), rank == 0 ? 1.0 : 0.0);
  // The neighbour search: this slab and its halo, no longer periodic along x.
  const Domain search = d.search_domain(0.1);
  EXPECT_DOUBLE_EQ(search.lower.x(), d.lower(0) - 0.1);
  EXPECT_FALSE(search.periodic[0]);
  EXPECT_DOUBLE_EQ(search.upper.y(), 1.0);
}

// In a coupled run the particles follow the fluid grid: each rank owns the particles in its own
// cells of a DMDA, here with a stretched axis.
TEST(Decomposition, FollowsTheCellsOfADistributedGrid) {
  const Domain domain{Vec3(0, 0, 0), Vec3(1, 2, 3), {false, false, false}};
  const PetscInt cells[3] = {12, 10, 8};
  DM da;
  ASSERT_EQ(DMDACreate3d(MPI_COMM_WORLD, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE,
                         DMDA_STENCIL_STAR, cells[0], cells[1], cells[2], PETSC_DECIDE,
                         PETSC_DECIDE, PETSC_DECIDE, 1, 1, nullptr, nullptr, nullptr, &da),
            0);
  ASSERT_EQ(DMSetUp(da), 0);
  std::array<std::vector<double>, 3> faces;
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i <= cells[k]; ++i) {
      const double s = double(i) / cells[k];
      faces[k].push_back(domain.length()(k) * (k == 1 ? s * s : s));  // y stretched
    }
  const Decomposition d = Decomposition::from_dmda(MPI_COMM_WORLD, da, domain, faces);
  PetscInt start[3], width[3];
  ASSERT_EQ(DMDAGetCorners(da, &start[0], &start[1], &start[2], &width[0], &width[1], &width[2]),
            0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(d.lower(k), faces[k][std::size_t(start[k])]) << k;
    EXPECT_DOUBLE_EQ(d.upper(k), faces[k][std::size_t(start[k] + width[k])]) << k;
  }
  // A point at the centre of each of this rank's corner cells is this rank's.
  const Vec3 centre(0.5 * (faces[0][std::size_t(start[0])] + faces[0][std::size_t(start[0]) + 1]),
                    0.5 * (faces[1][std::size_t(start[1])] + faces[1][std::size_t(start[1]) + 1]),
                    0.5 * (faces[2][std::size_t(start[2])] + faces[2][std::size_t(start[2]) + 1]));
  EXPECT_TRUE(d.owns(centre));
  DMDestroy(&da);
}

TEST(Decomposition, RefusesCutsThatDoNotTileTheBoxAndTooManyRanks) {
  const Domain domain{Vec3(0, 0, 0), Vec3(1, 1, 1), {false, false, false}};
  int size;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  EXPECT_THROW((Decomposition(MPI_COMM_WORLD, domain, {{{0.0, 0.5}, {0.0, 1.0}, {0.0, 1.0}}})),
               Error);  // does not reach x = 1
  EXPECT_THROW(
      (Decomposition(MPI_COMM_WORLD, domain, {{{0.0, 0.6, 0.4, 1.0}, {0.0, 1.0}, {0.0, 1.0}}})),
      Error);  // not increasing
  try {
    Decomposition::with_min_width(MPI_COMM_WORLD, domain, 0.9);  // room for one rank only
    FAIL() << "a box one halo wide was split over " << size << " ranks";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("too small for"), std::string::npos) << e.what();
  }
}

TEST(DistributedDem, PetscPartitionCoversTheBoxWithPartsWiderThanTheHalo) {
  auto system = make_bed();
  const Decomposition d =
      Decomposition::with_min_width(MPI_COMM_WORLD, bed_domain(), system->halo());
  int size;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  EXPECT_EQ(d.dims()[0] * d.dims()[1] * d.dims()[2], size);
  EXPECT_GE(d.narrowest(), system->halo());
  if (world_rank() == 0)
    std::printf("PETSc layout of %d ranks: %d x %d x %d\n", size, d.dims()[0], d.dims()[1],
                d.dims()[2]);
  // The rank boxes tile the box: every point has exactly one owner, the rank whose box holds it.
  for (double x : {0.0, 0.0061, 0.0119, 0.0239})
    for (double z : {0.0, 0.0049, 0.0101, 0.0199}) {
      const Vec3 point(x, 0.008, z);
      int mine = d.owns(point), owners = 0;
      MPI_Allreduce(&mine, &owners, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
      EXPECT_EQ(owners, 1) << x << " " << z;
      if (mine)
        for (int k = 0; k < 3; ++k) {
          EXPECT_GE(point(k), d.lower(k));
          EXPECT_LT(point(k), d.upper(k));
        }
    }
}

struct Comparison {
  double position = 0, velocity = 0, omega = 0;
  long moved = 0, ghosts = 0, contacts = 0;
  Energies reference, distributed;
  std::size_t particles = 0, reference_particles = 0;
};

// Runs `make` for `steps` on rank 0 alone and distributed over all ranks; on rank 0, the largest
// differences between the two.
template <class Make>
Comparison compare_with_one_rank(Make make, long steps) {
  Comparison c;
  std::map<long, Snapshot> reference;
  if (world_rank() == 0) {
    auto serial = make();
    serial->initialise();
    for (long n = 0; n < steps; ++n) serial->step();
    reference = gather_serial(*serial);
    c.reference = serial->energies();
  }
  auto system = make();
  system->distribute(Decomposition::with_min_width(MPI_COMM_WORLD, system->decomposition().domain(),
                                                   system->halo()));
  std::map<long, int> start_rank;
  for (std::size_t p = 0; p < system->particles.size(); ++p)
    start_rank[system->particles.id[p]] = 1;
  system->initialise();
  for (long n = 0; n < steps; ++n) {
    system->step();
    c.ghosts = std::max<long>(c.ghosts, long(system->ghosts()));
    c.contacts = std::max(c.contacts, system->energies().contacts);
  }
  for (std::size_t p = 0; p < system->particles.size(); ++p)
    c.moved += !start_rank.count(system->particles.id[p]);
  MPI_Allreduce(MPI_IN_PLACE, &c.moved, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &c.ghosts, 1, MPI_LONG, MPI_MAX, MPI_COMM_WORLD);
  c.distributed = system->energies();
  const auto distributed = gather(*system);
  c.particles = distributed.size();
  c.reference_particles = reference.size();
  for (const auto& [id, a] : reference) {
    if (!distributed.count(id)) continue;
    const Snapshot& b = distributed.at(id);
    c.position = std::max(
        c.position, system->decomposition().domain().minimum_image(a.position - b.position).norm());
    c.velocity = std::max(c.velocity, (a.velocity - b.velocity).norm());
    c.omega = std::max(c.omega, (a.omega - b.omega).norm());
  }
  if (world_rank() == 0)
    std::printf(
        "largest differences from one rank: position %.3g m, velocity %.3g m/s, angular "
        "velocity %.3g 1/s (%ld migrations, up to %ld ghosts, %ld contacts)\n",
        c.position, c.velocity, c.omega, c.moved, c.ghosts, c.contacts);
  return c;
}

TEST(DistributedDem, ContactHistoriesMoveWithTheirParticles) {
  const Comparison c = compare_with_one_rank(make_conveyor, 20000);
  if (world_rank() != 0) return;
  ASSERT_EQ(c.particles, c.reference_particles);
  EXPECT_GT(c.moved, 6);      // the belt carried stacks across rank boundaries
  EXPECT_EQ(c.contacts, 72);  // 2 with the floor and 4 between the dumbbells, per stack
  // Rounding gives ~1e-17 m and ~1e-14 m/s here (few contacts per particle, little chaos);
  // dropping the wall histories of migrating particles gives 2e-9 m and 6e-7 m/s, dropping their
  // pair histories 5e-10 m and 7e-7 m/s (both tried).
  EXPECT_LT(c.position, 1e-13);
  EXPECT_LT(c.velocity, 1e-10);
}

// A dilute gas of spheres and spheroid clumps in a box periodic every way, no gravity, hard
// collisions (dem/hard_collision.hpp) of restitution 0.9, each particle travelling a fifth of its
// diameter a step: collisions with ghosts, detected a step ahead, across rank boundaries.
std::unique_ptr<DemSystem> make_hard_gas() {
  std::vector<ParticleType> types{
      make_particle_type("bead", Sphere(radius), 1, 2500.0, 0),
      make_particle_type("rod", Spheroid::from_d_eq(2e-3, 2.5), 6, 2500.0, 0)};
  const Domain domain{Vec3(0, 0, 0), Vec3(0.024, 0.016, 0.02), {true, true, true}};
  const Material glass{
      .youngs_modulus = 5e9, .poisson_ratio = 0.25, .restitution = 0.9, .friction = 0.4};
  DemSettings settings;
  settings.time_step = 2e-4;
  settings.gravity = Vec3::Zero();
  settings.hard_particle_collisions = true;
  settings.skin = 2e-3;  // twice the farthest a sub-sphere (spinning rods too) travels a step
  auto system = std::make_unique<DemSystem>(
      types, std::vector<Material>{glass}, std::vector<Wall>{}, domain,
      make_normal_model("hertz_damped"), make_rotation_integrator("seelen_2016"), settings);
  auto scatter = [](long n, int k) {
    return std::fmod(std::sin(12.9898 * double(n) + 78.233 * k) * 43758.5453, 1.0);
  };
  long id = 0;
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 6; ++i, ++id) {
        const Vec3 x(0.004 * (i + 0.5), 0.004 * (j + 0.5), 0.005 * (k + 0.5));
        const Vec3 v(scatter(id, 0), scatter(id, 1), scatter(id, 2));
        if (id % 3 == 0)
          system->particles.add(id, 1, x, v,
                                Quat(Eigen::AngleAxisd(3 * scatter(id, 3), Vec3::UnitY())),
                                Vec3(200 * scatter(id, 4), 100 * scatter(id, 5), 0));
        else
          system->particles.add(id, 0, x, v);
      }
  return system;
}

TEST(DistributedDem, HardCollisionsGiveTheSameGasAsOneRank) {
  auto momentum = [](const DemSystem& s) {
    Vec3 sum = Vec3::Zero();
    for (std::size_t p = 0; p < s.particles.size(); ++p)
      sum += s.types()[s.particles.type[p]].mass * s.particles.velocity[p];
    MPI_Allreduce(MPI_IN_PLACE, sum.data(), 3, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return sum;
  };
  // A few collisions per particle: a hard-sphere gas is chaotic, each collision multiplying a
  // difference by about the mean free path over the radius; 3000 steps (60 collisions each)
  // separate the runs by centimetres from rounding alone.
  const long steps = 200;
  int ranks;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const Comparison c = compare_with_one_rank(make_hard_gas, steps);
  // The distributed run's collisions, summed: each rank counts its particles' halves.
  auto system = make_hard_gas();
  system->distribute(Decomposition::with_min_width(MPI_COMM_WORLD, system->decomposition().domain(),
                                                   system->halo()));
  system->initialise();
  const Vec3 momentum_before = momentum(*system);
  const double kinetic_before = system->energies().translational;
  for (int n = 0; n < steps; ++n) system->step();
  double collisions = system->hard_collisions();
  MPI_Allreduce(MPI_IN_PLACE, &collisions, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  const Vec3 momentum_after = momentum(*system);
  const double kinetic_after = system->energies().translational;
  // A restart carries the count on: its summary reports the whole run's collisions.
  const auto file = std::filesystem::temp_directory_path() /
                    ("shapeflow_hard_gas_" + std::to_string(ranks) + "_ranks.h5");
  write_checkpoint(file, *system, "");
  auto restarted = make_hard_gas();
  restarted->distribute(Decomposition::with_min_width(
      MPI_COMM_WORLD, restarted->decomposition().domain(), restarted->halo()));
  read_checkpoint(file, *restarted);
  double carried = restarted->hard_collisions();
  MPI_Allreduce(MPI_IN_PLACE, &carried, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  MPI_Barrier(MPI_COMM_WORLD);
  if (world_rank() != 0) return;
  std::printf("%.0f collisions on %d ranks; translational energy %.4g -> %.4g J\n", collisions,
              ranks, kinetic_before, kinetic_after);
  ASSERT_EQ(c.particles, c.reference_particles);
  EXPECT_GT(c.moved, 10);
  EXPECT_GT(collisions, 50);
  EXPECT_EQ(collisions, std::floor(collisions));  // both halves of every collision with a ghost
  EXPECT_EQ(carried, collisions);
  std::filesystem::remove(file);
  EXPECT_LT(kinetic_after, 0.9 * kinetic_before);  // e = 0.9 dissipates
  // Equal and opposite impulses: the momentum to rounding of the particles' (96 of them at
  // speeds up to 1.7 m/s).
  const double scale = 96 * make_hard_gas()->types()[1].mass;
  EXPECT_LT((momentum_after - momentum_before).norm(), 1e-14 * scale);
  // One collision with a ghost missed or applied on one side only changes a velocity by ~1 m/s.
  EXPECT_LT(c.position, 1e-9);
  EXPECT_LT(c.velocity, 1e-6);
}

TEST(DistributedDem, SameTrajectoriesAsOneRank) {
  // Reference: the whole system on rank 0 alone.
  const long steps = 6000;
  std::map<long, Snapshot> reference;
  Energies reference_energies;
  if (world_rank() == 0) {
    auto serial = make_bed();
    serial->initialise();
    for (long n = 0; n < steps; ++n) serial->step();
    reference = gather_serial(*serial);
    reference_energies = serial->energies();
  }
  auto system = make_bed();
  system->distribute(Decomposition::with_min_width(MPI_COMM_WORLD, bed_domain(), system->halo()));
  std::map<long, int> start_rank;
  for (std::size_t p = 0; p < system->particles.size(); ++p)
    start_rank[system->particles.id[p]] = 1;
  system->initialise();
  long ghosts = 0, contacts = 0;
  for (long n = 0; n < steps; ++n) {
    system->step();
    ghosts = std::max<long>(ghosts, long(system->ghosts()));
    contacts = std::max(contacts, system->energies().contacts);
  }
  // Particles that left the rank they started on.
  long moved = 0;
  for (std::size_t p = 0; p < system->particles.size(); ++p)
    moved += !start_rank.count(system->particles.id[p]);
  MPI_Allreduce(MPI_IN_PLACE, &moved, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &ghosts, 1, MPI_LONG, MPI_MAX, MPI_COMM_WORLD);
  const Energies energies = system->energies();
  const auto distributed = gather(*system);
  if (world_rank() != 0) return;
  EXPECT_GT(moved, 20);  // particles did cross rank boundaries
  EXPECT_GT(ghosts, 20);
  EXPECT_GE(contacts, 77);  // at least the lowest layer's on the floor
  ASSERT_EQ(distributed.size(), reference.size());
  // "To rounding": summation orders differ between the runs, and a dense granular flow amplifies
  // differences of 1e-16 by collisions. The bound 1e-9 m (a millionth of the radius) fails at once
  // if one ghost, one migration or one contact history is wrong: a lost tangential history
  // changes a velocity by ~1e-3 m/s in one step.
  double worst_x = 0, worst_v = 0, worst_w = 0;
  for (const auto& [id, a] : reference) {
    const Snapshot& b = distributed.at(id);
    worst_x = std::max(worst_x, bed_domain().minimum_image(a.position - b.position).norm());
    worst_v = std::max(worst_v, (a.velocity - b.velocity).norm());
    worst_w = std::max(worst_w, (a.omega - b.omega).norm());
  }
  RecordProperty("worst_position_difference", std::to_string(worst_x));
  std::printf(
      "largest differences from one rank: position %.3g m, velocity %.3g m/s, angular velocity "
      "%.3g 1/s (%ld migrations, up to %ld ghosts)\n",
      worst_x, worst_v, worst_w, moved, ghosts);
  EXPECT_LT(worst_x, 1e-9);
  EXPECT_LT(worst_v, 1e-6);
  EXPECT_LT(worst_w, 1e-2);
  EXPECT_EQ(energies.particles, long(reference.size()));
  EXPECT_NEAR(energies.translational, reference_energies.translational,
              1e-9 * reference_energies.translational);
  EXPECT_NEAR(energies.elastic, reference_energies.elastic, 1e-6 * reference_energies.elastic);
  EXPECT_EQ(energies.contacts, reference_energies.contacts);
}

}  // namespace
}  // namespace shapeflow::dem

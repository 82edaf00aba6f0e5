#include "dem/dem_output.hpp"

#include <fmt/format.h>
#include <mpi.h>

#include "core/error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/hdf5_file.hpp"
#include "core/io/xdmf.hpp"
#include "core/version.hpp"

namespace shapeflow::dem {

namespace {

template <class F>
std::vector<double> rows(std::size_t n, int columns, F&& row) {
  std::vector<double> out;
  out.reserve(n * columns);
  for (std::size_t i = 0; i < n; ++i) row(i, out);
  return out;
}

void push(std::vector<double>& out, const Vec3& v) {
  out.insert(out.end(), {v.x(), v.y(), v.z()});
}

void write_series(const std::filesystem::path& dir, const SnapshotSeries& series) {
  std::string xml =
      "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\" "
      "xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
      "  <Domain>\n    <Grid Name=\"particles\" GridType=\"Collection\" "
      "CollectionType=\"Temporal\">\n";
  for (const auto& [time, file] : series.snapshots)
    xml += fmt::format(
        "      <xi:include href=\"{}\" xpointer=\"xpointer(//Xdmf/Domain/Grid[1])\"/>\n", file);
  xml += "    </Grid>\n  </Domain>\n</Xdmf>\n";
  write_xdmf(dir / "particles.xmf", xml);
}

}  // namespace

SnapshotSeries snapshots_until(const std::filesystem::path& dir, double time) {
  SnapshotSeries series;
  for (std::size_t k = 0;; ++k) {
    const std::string name = fmt::format("particles_{:06d}", k);
    if (!std::filesystem::exists(dir / (name + ".h5"))) break;
    const double t = read_hdf5_attribute(dir / (name + ".h5"), "time");
    if (t > time * (1 + 1e-12)) break;
    series.snapshots.emplace_back(t, name + ".xmf");
  }
  return series;
}

void write_snapshot(const std::filesystem::path& dir, const DemSystem& system,
                    const std::string& case_text, SnapshotSeries& series) {
  const Particles& p = system.particles;
  const std::size_t n = p.size();  // this rank's; the file holds every rank's
  long total = long(n);
  MPI_Allreduce(MPI_IN_PLACE, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  const std::string name = fmt::format("particles_{:06d}", series.snapshots.size());
  Hdf5Writer h5(dir / (name + ".h5"), MPI_COMM_WORLD);
  h5.attribute("code_version", code_version());
  h5.attribute("date", utc_timestamp());
  h5.attribute("case", case_text);
  h5.attribute("time", system.time());
  h5.write_rows("/position", rows(n, 3, [&](std::size_t i, auto& o) { push(o, p.position[i]); }),
                3);
  h5.write_rows("/velocity", rows(n, 3, [&](std::size_t i, auto& o) { push(o, p.velocity[i]); }),
                3);
  h5.write_rows("/angular_velocity",
                rows(n, 3, [&](std::size_t i, auto& o) { push(o, system.omega_world(i)); }), 3);
  h5.write_rows("/quaternion",
                rows(n, 4,
                     [&](std::size_t i, auto& o) {
                       const Quat& q = p.orientation[i];
                       o.insert(o.end(), {q.w(), q.x(), q.y(), q.z()});
                     }),
                4);
  for (int axis = 0; axis < 3; ++axis)
    h5.write_rows(
        fmt::format("/axis_{}", "xyz"[axis]),
        rows(n, 3, [&](std::size_t i, auto& o) { push(o, p.orientation[i] * Vec3::Unit(axis)); }),
        3);
  h5.write_rows("/id", rows(n, 1, [&](std::size_t i, auto& o) { o.push_back(double(p.id[i])); }),
                1);
  h5.write_rows("/type", rows(n, 1, [&](std::size_t i, auto& o) { o.push_back(p.type[i]); }), 1);
  h5.close();
  series.snapshots.emplace_back(system.time(), name + ".xmf");
  int rank;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0) return;
  std::string xml = xdmf_point_set(name + ".h5", "/position", total,
                                   {{"velocity", "/velocity", 3},
                                    {"angular_velocity", "/angular_velocity", 3},
                                    {"quaternion", "/quaternion", 4},
                                    {"axis_x", "/axis_x", 3},
                                    {"axis_y", "/axis_y", 3},
                                    {"axis_z", "/axis_z", 3},
                                    {"id", "/id", 1},
                                    {"type", "/type", 1}});
  xml.replace(xml.find("<Grid Name=\"points\" GridType=\"Uniform\">"), 38,
              fmt::format("<Grid Name=\"points\" GridType=\"Uniform\">\n      <Time Value=\"{}\"/>",
                          system.time()));
  write_xdmf(dir / (name + ".xmf"), xml);
  write_series(dir, series);
}

EnergyLog::EnergyLog(const std::filesystem::path& path) : path_(path) {
  int rank;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  writer_ = rank == 0;
  if (!writer_) return;
  out_.open(partial_path(path));
  if (!out_) throw Error("could not open " + partial_path(path).string());
  out_ << "time,step,translational,rotational,elastic,potential,total,momentum_x,momentum_y,"
          "momentum_z,angular_momentum_x,angular_momentum_y,angular_momentum_z,contacts,"
          "neighbour_rebuilds\n";
}

void EnergyLog::write(const DemSystem& s) {
  const Energies e = s.energies();
  if (!writer_) return;
  out_ << fmt::format(
      "{:.10g},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}"
      ",{},{}\n",
      s.time(), s.step_count(), e.translational, e.rotational, e.elastic, e.potential, e.total(),
      e.momentum.x(), e.momentum.y(), e.momentum.z(), e.angular_momentum.x(),
      e.angular_momentum.y(), e.angular_momentum.z(), e.contacts, s.neighbours().rebuilds());
}

void EnergyLog::close() {
  if (!writer_) return;
  out_.close();
  commit_partial(path_);
}

void write_checkpoint(const std::filesystem::path& path, DemSystem& system,
                      const std::string& case_text, std::optional<double> wall_time) {
  const DemSystem::State state = system.checkpoint();
  const Particles& p = system.particles;
  const std::size_t n = p.size();
  // Each rank writes its particles and the histories of their contacts (a contact across two
  // ranks twice, the same); rank 0 the time and the walls.
  int rank;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const bool first = rank == 0;
  Hdf5Writer h5(path, MPI_COMM_WORLD);
  h5.attribute("code_version", code_version());
  h5.attribute("case", case_text);
  h5.attribute("format", "shapeflow-dem-checkpoint-2");
  if (wall_time) h5.attribute("wall_time", *wall_time);
  h5.write_rows("/time_steps",
                first ? std::vector<double>{state.time, double(state.steps), state.hard_collisions}
                      : std::vector<double>{},
                1);
  h5.write_rows("/particles/id",
                rows(n, 1, [&](std::size_t i, auto& o) { o.push_back(double(p.id[i])); }), 1);
  h5.write_rows("/particles/type",
                rows(n, 1, [&](std::size_t i, auto& o) { o.push_back(p.type[i]); }), 1);
  h5.write_rows("/particles/position",
                rows(n, 3, [&](std::size_t i, auto& o) { push(o, p.position[i]); }), 3);
  h5.write_rows("/particles/velocity",
                rows(n, 3, [&](std::size_t i, auto& o) { push(o, p.velocity[i]); }), 3);
  h5.write_rows("/particles/omega_body",
                rows(n, 3, [&](std::size_t i, auto& o) { push(o, p.omega_body[i]); }), 3);
  h5.write_rows("/particles/orientation",
                rows(n, 4,
                     [&](std::size_t i, auto& o) {
                       o.insert(o.end(), {p.orientation[i].w(), p.orientation[i].x(),
                                          p.orientation[i].y(), p.orientation[i].z()});
                     }),
                4);
  h5.write_rows("/walls/point",
                rows(first ? state.wall_points.size() : 0, 3,
                     [&](std::size_t i, auto& o) { push(o, state.wall_points[i]); }),
                3);
  h5.write_rows("/walls/impulse",
                rows(first ? state.wall_impulses.size() : 0, 3,
                     [&](std::size_t i, auto& o) { push(o, state.wall_impulses[i]); }),
                3);
  auto history_row = [](const ContactHistory& h, std::vector<double>& o) {
    o.insert(o.end(),
             {h.tangential_force[0], h.tangential_force[1], h.tangential_force[2], h.max_overlap});
  };
  h5.write_rows("/walls/keys",
                rows(state.wall_history.size(), 2,
                     [&](std::size_t i, auto& o) {
                       o.insert(o.end(), {double(state.wall_history[i].sub),
                                          double(state.wall_history[i].wall)});
                     }),
                2);
  h5.write_rows(
      "/walls/history",
      rows(state.wall_history.size(), 4,
           [&](std::size_t i, auto& o) { history_row(state.wall_history[i].history, o); }),
      4);
  h5.write_rows(
      "/contacts/keys",
      rows(state.pair_history.size(), 2,
           [&](std::size_t i, auto& o) {
             o.insert(o.end(), {double(state.pair_history[i].a), double(state.pair_history[i].b)});
           }),
      2);
  h5.write_rows(
      "/contacts/history",
      rows(state.pair_history.size(), 4,
           [&](std::size_t i, auto& o) { history_row(state.pair_history[i].history, o); }),
      4);
  h5.close();
}

void read_checkpoint(const std::filesystem::path& path, DemSystem& system) {
  if (!std::filesystem::exists(path))
    throw InputError("--restart: no such checkpoint: " + path.string());
  const std::string format = read_hdf5_string_attribute(path, "format");
  if (format != "shapeflow-dem-checkpoint-1" && format != "shapeflow-dem-checkpoint-2")
    throw InputError("--restart: " + path.string() +
                     " is not a shapeflow DEM checkpoint of a known version");
  auto read = [&](const std::string& name) { return read_hdf5_dataset(path, name).values; };
  const auto ts = read("/time_steps");
  const auto id = read("/particles/id"), type = read("/particles/type"),
             x = read("/particles/position"), v = read("/particles/velocity"),
             w = read("/particles/omega_body"), q = read("/particles/orientation");
  Particles restored;
  for (std::size_t i = 0; i < id.size(); ++i) {
    if (type[i] < 0 || type[i] >= double(system.types().size()))
      throw InputError("--restart: " + path.string() +
                       " has a particle of a type the case does not define");
    restored.add(std::int64_t(id[i]), int(type[i]), {x[3 * i], x[3 * i + 1], x[3 * i + 2]},
                 {v[3 * i], v[3 * i + 1], v[3 * i + 2]},
                 Quat(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]),
                 {w[3 * i], w[3 * i + 1], w[3 * i + 2]});
  }
  DemSystem::State state;
  state.time = ts[0];
  state.steps = long(ts[1]);
  state.hard_collisions = ts.size() > 2 ? ts[2] : 0;  // earlier checkpoints did not keep them
  const auto points = read("/walls/point"), wall_history = read("/walls/history");
  for (std::size_t i = 0; i + 2 < points.size(); i += 3)
    state.wall_points.push_back({points[i], points[i + 1], points[i + 2]});
  if (hdf5_has_object(path, "/walls/impulse")) {  // earlier checkpoints did not keep them
    const auto impulse = read("/walls/impulse");
    for (std::size_t i = 0; i + 2 < impulse.size(); i += 3)
      state.wall_impulses.push_back({impulse[i], impulse[i + 1], impulse[i + 2]});
  }
  auto history = [](const std::vector<double>& h, std::size_t i) {
    ContactHistory c;
    c.tangential_force[0] = h[4 * i];
    c.tangential_force[1] = h[4 * i + 1];
    c.tangential_force[2] = h[4 * i + 2];
    c.max_overlap = h[4 * i + 3];
    return c;
  };
  const std::size_t walls = system.walls().size();
  if (format == "shapeflow-dem-checkpoint-1") {  // every sub-sphere x wall, in particle order
    std::size_t a = 0;
    for (std::size_t i = 0; i < restored.size(); ++i)
      for (std::size_t k = 0; k < system.types()[restored.type[i]].spheres.size(); ++k, ++a)
        for (std::size_t w = 0; w < walls && (a * walls + w) * 4 < wall_history.size(); ++w)
          if (const ContactHistory h = history(wall_history, a * walls + w); h.max_overlap != 0)
            state.wall_history.push_back({restored.id[i] * 1024 + std::int64_t(k), int(w), h});
  } else {
    const auto wall_keys = read("/walls/keys");
    for (std::size_t i = 0; i < wall_history.size() / 4; ++i)
      state.wall_history.push_back(
          {std::int64_t(wall_keys[2 * i]), int(wall_keys[2 * i + 1]), history(wall_history, i)});
  }
  // Every rank has read every particle: each keeps its own, whatever the ranks that wrote them.
  system.particles = restored;
  system.keep_owned();
  const auto keys = read("/contacts/keys"), pair_history = read("/contacts/history");
  for (std::size_t i = 0; i < pair_history.size() / 4; ++i)
    state.pair_history.push_back(
        {std::int64_t(keys[2 * i]), std::int64_t(keys[2 * i + 1]), history(pair_history, i)});
  system.restore(state);
}

}  // namespace shapeflow::dem

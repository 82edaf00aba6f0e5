#include "dem/particle_exchange.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>

namespace shapeflow::dem {

namespace {

// What a particle carries to another rank.
struct PackedParticle {
  std::int64_t id;
  int type;
  double x[3], v[3], q[4], w[3], external_force[3], external_torque[3];
};

// What a ghost needs each step.
struct PackedState {
  double x[3], v[3], q[4], w[3];
};

void put(double* out, const Vec3& v) {
  out[0] = v.x();
  out[1] = v.y();
  out[2] = v.z();
}
Vec3 get(const double* in) {
  return {in[0], in[1], in[2]};
}
void put(double* out, const Quat& q) {
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}
Quat get_quat(const double* in) {
  return Quat(in[0], in[1], in[2], in[3]);
}

PackedParticle pack(const Particles& p, std::size_t i, int axis, double shift) {
  PackedParticle o{};
  o.id = p.id[i];
  o.type = p.type[i];
  Vec3 x = p.position[i];
  x(axis) += shift;
  put(o.x, x);
  put(o.v, p.velocity[i]);
  put(o.q, p.orientation[i]);
  put(o.w, p.omega_body[i]);
  if (p.has_external_loads()) {
    put(o.external_force, p.external_force[i]);
    put(o.external_torque, p.external_torque[i]);
  }
  return o;
}

void append(Particles& p, const std::vector<PackedParticle>& in) {
  for (const auto& o : in) {
    p.add(o.id, o.type, get(o.x), get(o.v), get_quat(o.q), get(o.w));
    if (p.has_external_loads()) {
      p.external_force.back() = get(o.external_force);
      p.external_torque.back() = get(o.external_torque);
    }
  }
}

int or_null(int rank) {
  return rank < 0 ? MPI_PROC_NULL : rank;
}

}  // namespace

// `expected`: the count to receive when known (the ghosts of each step), else -1 and the counts
// go first.
template <class T>
std::vector<T> ParticleExchange::sendrecv(const std::vector<T>& out, int to, int from, int tag,
                                          long expected) {
  const auto start = std::chrono::steady_clock::now();
  long count_in = expected;
  if (expected < 0) {
    long count_out = long(out.size());
    MPI_Sendrecv(&count_out, 1, MPI_LONG, to, tag, &count_in, 1, MPI_LONG, from, tag, d_.comm(),
                 MPI_STATUS_IGNORE);
    if (to != MPI_PROC_NULL) ++messages_;
  }
  std::vector<T> in(std::size_t(from == MPI_PROC_NULL ? 0 : count_in));
  MPI_Sendrecv(out.data(), int(out.size() * sizeof(T)), MPI_BYTE, to, tag + 1, in.data(),
               int(in.size() * sizeof(T)), MPI_BYTE, from, tag + 1, d_.comm(), MPI_STATUS_IGNORE);
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (to != MPI_PROC_NULL) {
    ++messages_;
    bytes_ += long(out.size() * sizeof(T));
  }
  return in;
}

void ParticleExchange::migrate(Particles& p, std::vector<NeighbourList::KeyedHistory>& pairs,
                               std::vector<KeyedWallHistory>& walls) {
  const Domain& domain = d_.domain();
  for (std::size_t i = 0; i < p.size(); ++i) p.position[i] = domain.wrap(p.position[i]);
  for (int axis = 0; axis < 3; ++axis) {
    if (!d_.split(axis)) continue;
    const int here = d_.coords()[axis], slabs = d_.dims()[axis];
    // One hop per round; a particle placed far from its owner (a restart on other ranks never
    // needs this: every rank then reads every particle) takes several.
    for (int round = 0; round < slabs; ++round) {
      std::vector<PackedParticle> out[2];
      std::vector<std::int64_t> leaving[2];
      std::size_t kept = 0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        int hop = d_.slab(axis, p.position[i](axis)) - here;
        if (domain.periodic[axis]) {  // the shorter way round
          if (hop > slabs / 2)
            hop -= slabs;
          else if (hop < -slabs / 2)
            hop += slabs;
        }
        if (hop == 0) {
          if (kept != i) {
            const std::size_t from = i, to = kept;
            p.for_each_field([&](auto& field) { field[to] = field[from]; });
          }
          ++kept;
          continue;
        }
        const int side = hop < 0 ? 0 : 1;
        out[side].push_back(pack(p, i, axis, 0));
        leaving[side].push_back(p.id[i]);
      }
      p.resize(kept);
      for (int side = 0; side < 2; ++side) {
        std::sort(leaving[side].begin(), leaving[side].end());
        auto leaves = [&](std::int64_t id) {
          return std::binary_search(leaving[side].begin(), leaving[side].end(), id);
        };
        std::vector<NeighbourList::KeyedHistory> pairs_out;
        for (const auto& h : pairs)
          if (leaves(owner_id(h.a)) || leaves(owner_id(h.b))) pairs_out.push_back(h);
        std::vector<KeyedWallHistory> walls_out, walls_kept;
        for (const auto& h : walls) (leaves(owner_id(h.sub)) ? walls_out : walls_kept).push_back(h);
        walls.swap(walls_kept);
        const int to = or_null(d_.neighbour(axis, side == 0 ? -1 : 1));
        const int from = or_null(d_.neighbour(axis, side == 0 ? 1 : -1));
        append(p, sendrecv(out[side], to, from, 10 + 10 * side));
        for (const auto& h : sendrecv(pairs_out, to, from, 12 + 10 * side)) pairs.push_back(h);
        for (const auto& h : sendrecv(walls_out, to, from, 14 + 10 * side)) walls.push_back(h);
      }
      int misplaced = 0;
      for (std::size_t i = 0; i < p.size() && !misplaced; ++i)
        misplaced = d_.slab(axis, p.position[i](axis)) != here;
      const auto start = std::chrono::steady_clock::now();
      MPI_Allreduce(MPI_IN_PLACE, &misplaced, 1, MPI_INT, MPI_MAX, d_.comm());
      seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (!misplaced) break;
    }
  }
}

void ParticleExchange::build_ghosts(Particles& p, double halo) {
  stages_.clear();
  const std::size_t locals = p.size();
  for (int axis = 0; axis < 3; ++axis) {
    if (!d_.split(axis)) continue;
    // Both directions send from what was here before this axis: what arrives from above lies
    // above this rank's box and is not passed back down.
    const std::size_t candidates = p.size();
    for (int side : {-1, 1}) {
      Stage s;
      s.axis = axis;
      s.tag = 100 + 2 * int(stages_.size());
      s.to = or_null(d_.neighbour(axis, side));
      s.from = or_null(d_.neighbour(axis, -side));
      std::vector<PackedParticle> out;
      if (s.to != MPI_PROC_NULL) {
        s.shift = d_.periodic_shift(axis, side);
        const double lower = d_.lower(axis) + halo, upper = d_.upper(axis) - halo;
        for (std::size_t i = 0; i < candidates; ++i) {
          const double x = p.position[i](axis);
          if (side < 0 ? x < lower : x >= upper) {
            s.send.push_back(int(i));
            out.push_back(pack(p, i, axis, s.shift));
          }
        }
      }
      const auto in = sendrecv(out, s.to, s.from, s.tag);
      s.receive = int(in.size());
      append(p, in);
      stages_.push_back(std::move(s));
    }
  }
  ghosts_ = p.size() - locals;
  ghost_id_.assign(p.id.begin() + long(locals), p.id.end());
  ghost_type_.assign(p.type.begin() + long(locals), p.type.end());
}

void ParticleExchange::append_ghosts(Particles& p) {
  const std::size_t locals = p.size();
  p.resize(locals + ghosts_);
  std::size_t next = locals;
  std::vector<PackedState> out;
  for (const Stage& s : stages_) {
    out.clear();
    for (int i : s.send) {
      PackedState o;
      Vec3 x = p.position[std::size_t(i)];
      x(s.axis) += s.shift;
      put(o.x, x);
      put(o.v, p.velocity[std::size_t(i)]);
      put(o.q, p.orientation[std::size_t(i)]);
      put(o.w, p.omega_body[std::size_t(i)]);
      out.push_back(o);
    }
    const auto in = sendrecv(out, s.to, s.from, s.tag, s.receive);
    for (const auto& o : in) {
      p.position[next] = get(o.x);
      p.velocity[next] = get(o.v);
      p.orientation[next] = get_quat(o.q);
      p.omega_body[next] = get(o.w);
      ++next;
    }
  }
  for (std::size_t g = 0; g < ghosts_; ++g) {
    const std::size_t i = locals + g;
    p.id[i] = ghost_id_[g];
    p.type[i] = ghost_type_[g];
    p.force[i] = p.torque[i] = Vec3::Zero();
    if (p.has_external_loads()) p.external_force[i] = p.external_torque[i] = Vec3::Zero();
  }
}

}  // namespace shapeflow::dem

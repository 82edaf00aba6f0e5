#include "dem/neighbour_list.hpp"

#include <algorithm>
#include <unordered_map>

namespace shapeflow::dem {

bool NeighbourList::needs_rebuild(const SubSpheres& s) const {
  if (reference_.size() != s.size()) return true;
  const double limit = 0.25 * skin_ * skin_;  // (skin / 2)^2
  for (std::size_t i = 0; i < s.size(); ++i)
    if (domain_.minimum_image(s.centre[i] - reference_[i]).squaredNorm() > limit) return true;
  return false;
}

std::vector<NeighbourList::KeyedHistory> NeighbourList::active_histories() const {
  std::vector<KeyedHistory> active;
  for (const auto& p : pairs_)
    if (p.history.max_overlap > 0 && p.a < int(key_a_.size()) && p.b < int(key_a_.size()))
      active.push_back({key_a_[p.a], key_a_[p.b], p.history});
  return active;
}

void NeighbourList::restore(const std::vector<KeyedHistory>& histories) {
  restored_ = histories;
  pairs_.clear();
  request_rebuild();
}

namespace {
struct PairKeyHash {
  std::size_t operator()(const std::pair<std::int64_t, std::int64_t>& k) const {
    return std::hash<std::int64_t>()(k.first * 1000003LL ^ k.second);
  }
};
}  // namespace

void NeighbourList::rebuild(const SubSpheres& s) {
  ++rebuilds_;
  // The histories of the current contacts, by the pair's stable keys.
  std::unordered_map<std::pair<std::int64_t, std::int64_t>, ContactHistory, PairKeyHash> kept;
  for (const auto& p : active_histories()) kept[{p.a, p.b}] = p.history;
  for (const auto& p : restored_) kept[{p.a, p.b}] = p.history;
  restored_.clear();
  reference_ = s.centre;
  key_a_ = s.key;
  pairs_.clear();
  if (s.size() == 0) return;

  double largest = 0;
  for (double r : s.radius) largest = std::max(largest, r);
  const double reach = 2 * largest + skin_;
  const Vec3 length = domain_.length();
  Eigen::Vector3i cells;
  for (int k = 0; k < 3; ++k) cells(k) = std::max(1, int(length(k) / reach));
  auto cell_of = [&](const Vec3& x) {
    Eigen::Vector3i c;
    for (int k = 0; k < 3; ++k) {
      c(k) = int(std::floor((x(k) - domain_.lower(k)) / length(k) * cells(k)));
      c(k) = domain_.periodic[k] ? ((c(k) % cells(k)) + cells(k)) % cells(k)
                                 : std::clamp(c(k), 0, cells(k) - 1);
    }
    return c;
  };
  auto flat = [&](const Eigen::Vector3i& c) {
    return (c.z() * cells.y() + c.y()) * cells.x() + c.x();
  };

  // Counting sort of the sub-spheres into cells.
  const int total = cells.prod();
  std::vector<int> start(total + 1, 0), order(s.size()), cell(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) ++start[(cell[i] = flat(cell_of(s.centre[i]))) + 1];
  for (int c = 0; c < total; ++c) start[c + 1] += start[c];
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < s.size(); ++i) order[fill[cell[i]]++] = int(i);

  std::vector<int> neighbours;
  for (std::size_t a = 0; a < s.size(); ++a) {
    const Eigen::Vector3i c = cell_of(s.centre[a]);
    neighbours.clear();
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          Eigen::Vector3i n = c + Eigen::Vector3i(dx, dy, dz);
          bool inside = true;
          for (int k = 0; k < 3; ++k) {
            if (domain_.periodic[k])
              n(k) = ((n(k) % cells(k)) + cells(k)) % cells(k);
            else if (n(k) < 0 || n(k) >= cells(k))
              inside = false;
          }
          if (inside) neighbours.push_back(flat(n));
        }
    std::sort(neighbours.begin(), neighbours.end());
    neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
    for (int n : neighbours)
      for (int k = start[n]; k < start[n + 1]; ++k) {
        const int b = order[k];
        if (b <= int(a) || s.owner[b] == s.owner[a]) continue;
        const double cutoff = s.radius[a] + s.radius[b] + skin_;
        if (domain_.minimum_image(s.centre[a] - s.centre[b]).squaredNorm() < cutoff * cutoff)
          pairs_.push_back({int(a), b, effective(s.radius[a], s.radius[b]), {}});
      }
  }
  // Pairs in order of their first sub-sphere, then the second: the list, and so the order in
  // which forces are summed, depends on the positions only.
  std::sort(pairs_.begin(), pairs_.end(),
            [](const auto& x, const auto& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  for (auto& p : pairs_) {
    auto it = kept.find({s.key[p.a], s.key[p.b]});
    if (it != kept.end()) p.history = it->second;
  }
}

}  // namespace shapeflow::dem

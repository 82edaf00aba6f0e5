#include "core/geometry/nearest_neighbour.hpp"

#include <cmath>
#include <limits>
#include <unordered_map>

namespace shapeflow {

namespace {
struct CellKey {
  long i, j, k;
  bool operator==(const CellKey&) const = default;
};
struct CellHash {
  std::size_t operator()(const CellKey& c) const {
    return std::hash<long>()(c.i * 73856093L ^ c.j * 19349663L ^ c.k * 83492791L);
  }
};
}  // namespace

std::vector<double> nearest_neighbour_distances(const std::vector<Vec3>& points, double cell) {
  std::unordered_map<CellKey, std::vector<std::size_t>, CellHash> grid;
  auto key = [cell](const Vec3& p) {
    return CellKey{long(std::floor(p.x() / cell)), long(std::floor(p.y() / cell)),
                   long(std::floor(p.z() / cell))};
  };
  for (std::size_t n = 0; n < points.size(); ++n) grid[key(points[n])].push_back(n);

  std::vector<double> nearest(points.size(), std::numeric_limits<double>::infinity());
  for (std::size_t n = 0; n < points.size(); ++n) {
    const CellKey c = key(points[n]);
    // Widen the search ring until a neighbour is found and no closer one can lie further out.
    for (long reach = 1; reach < 64; ++reach) {
      double best = std::numeric_limits<double>::infinity();
      for (long i = c.i - reach; i <= c.i + reach; ++i)
        for (long j = c.j - reach; j <= c.j + reach; ++j)
          for (long k = c.k - reach; k <= c.k + reach; ++k) {
            const auto it = grid.find({i, j, k});
            if (it == grid.end()) continue;
            for (std::size_t m : it->second)
              if (m != n) best = std::min(best, (points[m] - points[n]).norm());
          }
      if (best <= reach * cell) {
        nearest[n] = best;
        break;
      }
    }
  }
  return nearest;
}

}  // namespace shapeflow

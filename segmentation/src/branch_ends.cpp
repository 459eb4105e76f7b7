#include "valvesph/segmentation/branch_ends.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>
#include <queue>
#include <set>
#include <unordered_map>

#include "valvesph/core/log.hpp"

namespace vsph::seg {
namespace {

// Shortest branch cut: label noise makes bumps a few voxels high, real branch ends are longer.
constexpr double kMinBranchMm = 10.0;

}  // namespace

std::vector<size_t> opening_voxels(const LabelGrid& g, int32_t lumen,
                                   const std::vector<int32_t>& neighbours) {
  std::vector<size_t> out;
  for (size_t idx = 0; idx < g.count(); ++idx) {
    if (g.labels[idx] != lumen) continue;
    const Eigen::Vector3i p = g.ijk(idx);
    bool open = false;
    for (int a = 0; a < 3 && !open; ++a) {
      open = p[a] == 0 || p[a] == g.size[a] - 1;
      for (int s : {-1, 1}) {
        Eigen::Vector3i q = p;
        q[a] += s;
        open = open || (g.inside(q.x(), q.y(), q.z()) &&
                        std::count(neighbours.begin(), neighbours.end(),
                                   g.labels[g.index(q.x(), q.y(), q.z())]));
      }
    }
    if (open) out.push_back(idx);
  }
  return out;
}

std::vector<OpeningSpec> cut_branch_ends(LabelGrid& g, int32_t lumen,
                                         const std::vector<size_t>& seeds) {
  // Compact ids of the lumen voxels.
  std::vector<size_t> vox;
  std::unordered_map<size_t, int> id;
  for (size_t idx = 0; idx < g.count(); ++idx)
    if (g.labels[idx] == lumen) id[idx] = static_cast<int>(vox.size()), vox.push_back(idx);
  auto neighbour = [&](int v, int di, int dj, int dk) {
    const Eigen::Vector3i p = g.ijk(vox[v]) + Eigen::Vector3i(di, dj, dk);
    if (!g.inside(p.x(), p.y(), p.z())) return -1;
    auto it = id.find(g.index(p.x(), p.y(), p.z()));
    return it == id.end() ? -1 : it->second;
  };
  // Distance along the label from the seeds (Dijkstra, 6-connected, steps of the spacing).
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(vox.size(), inf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  for (size_t s : seeds)
    if (auto it = id.find(s); it != id.end()) d[it->second] = 0, q.push({0.0, it->second});
  while (!q.empty()) {
    auto [dv, v] = q.top();
    q.pop();
    if (dv > d[v]) continue;
    for (int a = 0; a < 3; ++a)
      for (int s : {-1, 1}) {
        const int u = neighbour(v, a == 0 ? s : 0, a == 1 ? s : 0, a == 2 ? s : 0);
        if (u >= 0 && dv + g.spacing[a] < d[u]) d[u] = dv + g.spacing[a], q.push({d[u], u});
      }
  }
  // Pieces: 26-connected voxels of one band.
  const double bw = 2 * g.spacing.minCoeff();
  auto band = [&](int v) { return static_cast<int>(d[v] / bw); };
  std::vector<int> parent(vox.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  auto each_neighbour = [&](int v, auto f) {
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
          if (di || dj || dk)
            if (int u = neighbour(v, di, dj, dk); u >= 0 && d[u] < inf) f(u);
  };
  for (size_t v = 0; v < vox.size(); ++v)
    if (d[v] < inf)
      each_neighbour(static_cast<int>(v), [&](int u) {
        if (band(u) == band(static_cast<int>(v))) parent[find(u)] = find(static_cast<int>(v));
      });
  struct Piece {
    int band = 0;
    size_t count = 0;
    Vector3d sum = Vector3d::Zero();
    std::set<int> up, down;  // neighbouring pieces one band nearer / farther
  };
  std::map<int, Piece> piece;  // by root
  for (size_t v = 0; v < vox.size(); ++v) {
    if (d[v] == inf) continue;
    Piece& p = piece[find(static_cast<int>(v))];
    p.band = band(static_cast<int>(v));
    ++p.count;
    p.sum += g.world(vox[v]);
    each_neighbour(static_cast<int>(v), [&](int u) {
      if (band(u) == p.band + 1) p.down.insert(find(u));
      if (band(u) == p.band - 1) p.up.insert(find(u));
    });
  }
  auto centroid = [&](int r) { return Vector3d(piece[r].sum / double(piece[r].count)); };
  struct End {
    std::vector<int> chain;  // tip first
    double length, diameter;
  };
  std::vector<End> ends;
  for (auto& [r, p] : piece) {
    if (!p.down.empty() || p.band == 0) continue;
    std::vector<int> chain{r};
    int c = r;
    while (piece[c].up.size() == 1 && piece[*piece[c].up.begin()].down.size() == 1)
      chain.push_back(c = *piece[c].up.begin());
    const double area = piece[chain[chain.size() / 2]].count * g.voxel_volume() / bw;
    const double dia = std::sqrt(4 * area / std::numbers::pi);
    const double len = chain.size() * bw;
    if (len >= std::max(1.5 * dia, kMinBranchMm)) ends.push_back({chain, len, dia});
  }
  std::sort(ends.begin(), ends.end(), [](auto& a, auto& b) { return a.length > b.length; });
  std::vector<OpeningSpec> out;
  for (const End& e : ends) {
    const size_t cut = std::max<size_t>(2, std::lround(0.5 * e.diameter / bw));
    const size_t back =
        std::min(e.chain.size() - 1, cut + std::max<size_t>(1, std::lround(e.diameter / bw)));
    if (cut >= e.chain.size()) continue;
    const Vector3d c = centroid(e.chain[cut]);
    const Vector3d n =
        (back > cut ? c - centroid(e.chain[back]) : centroid(e.chain[0]) - c).normalized();
    std::set<int> branch(e.chain.begin(), e.chain.begin() + back + 1);
    size_t erased = 0;
    for (size_t v = 0; v < vox.size(); ++v)
      if (d[v] < inf && branch.count(find(static_cast<int>(v))) && (g.world(vox[v]) - c).dot(n) > 0)
        g.labels[vox[v]] = 0, ++erased;
    const std::string name = "branch_end_" + std::to_string(out.size() + 1);
    log::info() << g.source.string() << ": " << name << ": branch " << e.length << " mm long, "
                << e.diameter << " mm across, cut at " << c.transpose() << " mm (" << erased
                << " voxels beyond removed)";
    // The surface closes half a voxel beyond the last voxel centre.
    out.push_back({name, "outlet", c + 0.5 * g.spacing.minCoeff() * n, n});
  }
  return out;
}

}  // namespace vsph::seg

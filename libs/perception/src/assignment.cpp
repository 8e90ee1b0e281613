#include "helmsman/perception/assignment.hpp"

#include <algorithm>
#include <limits>

namespace helmsman::perception {
namespace {

// Classic potentials formulation for n <= m; a is n x m, 1-based in the loops.
std::vector<int> hungarian(const Eigen::MatrixXd& a) {
  const int n = int(a.rows()), m = int(a.cols());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(std::size_t(n + 1)), v(std::size_t(m + 1)), minv(std::size_t(m + 1));
  std::vector<int> p(std::size_t(m + 1)), way(std::size_t(m + 1));
  std::vector<char> used(std::size_t(m + 1));
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::fill(minv.begin(), minv.end(), inf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[std::size_t(j0)] = 1;
      const int i0 = p[std::size_t(j0)];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[std::size_t(j)]) continue;
        const double cur = a(i0 - 1, j - 1) - u[std::size_t(i0)] - v[std::size_t(j)];
        if (cur < minv[std::size_t(j)]) {
          minv[std::size_t(j)] = cur;
          way[std::size_t(j)] = j0;
        }
        if (minv[std::size_t(j)] < delta) {
          delta = minv[std::size_t(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[std::size_t(j)]) {
          u[std::size_t(p[std::size_t(j)])] += delta;
          v[std::size_t(j)] -= delta;
        } else {
          minv[std::size_t(j)] -= delta;
        }
      }
      j0 = j1;
    } while (p[std::size_t(j0)] != 0);
    do {
      const int j1 = way[std::size_t(j0)];
      p[std::size_t(j0)] = p[std::size_t(j1)];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> row_to_col(std::size_t(n), -1);
  for (int j = 1; j <= m; ++j) {
    if (p[std::size_t(j)] != 0) row_to_col[std::size_t(p[std::size_t(j)] - 1)] = j - 1;
  }
  return row_to_col;
}

}  // namespace

std::vector<int> solve_assignment(const Eigen::MatrixXd& cost, double forbidden) {
  const int rows = int(cost.rows()), cols = int(cost.cols());
  std::vector<int> result(std::size_t(rows), -1);
  if (rows == 0 || cols == 0) return result;
  // Forbidden pairs get a cost above any feasible total, then are dropped afterwards.
  const Eigen::MatrixXd clipped = cost.cwiseMin(forbidden);
  const double big = forbidden * (1.0 + double(std::max(rows, cols)));
  Eigen::MatrixXd square =
      Eigen::MatrixXd::Constant(std::max(rows, cols), std::max(rows, cols), 0.0);
  square.topLeftCorner(rows, cols) = (clipped.array() >= forbidden).select(big, clipped);
  const std::vector<int> assigned = hungarian(square);
  for (int r = 0; r < rows; ++r) {
    const int c = assigned[std::size_t(r)];
    if (c >= 0 && c < cols && cost(r, c) < forbidden) result[std::size_t(r)] = c;
  }
  return result;
}

}  // namespace helmsman::perception

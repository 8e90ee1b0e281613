#pragma once
// Minimum-cost assignment (Hungarian / Kuhn-Munkres, O(n^2 m)) for data association.

#include <Eigen/Core>
#include <vector>

namespace helmsman::perception {

// For each row of cost (rows x cols, any shape), the column assigned to it or -1. Entries
// >= forbidden are never assigned; the total of the assigned costs is minimal.
std::vector<int> solve_assignment(const Eigen::MatrixXd& cost, double forbidden);

}  // namespace helmsman::perception

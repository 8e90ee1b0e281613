#include "linear_model.hpp"

namespace helmsman::planner::detail {

int LinearModel::add_column(double lo, double hi, double cost, bool integer) {
  col_lo_.push_back(lo);
  col_hi_.push_back(hi);
  cost_.push_back(cost);
  is_integer_.push_back(integer ? 1 : 0);
  integers_ += integer ? 1 : 0;
  return columns() - 1;
}

void LinearModel::add_row(const std::vector<Term>& terms, double lo, double hi) {
  const int row = rows();
  for (const Term& t : terms) {
    if (t.coefficient == 0.0) continue;
    entry_row_.push_back(row);
    entry_col_.push_back(t.column);
    entry_value_.push_back(t.coefficient);
  }
  row_lo_.push_back(lo);
  row_hi_.push_back(hi);
}

}  // namespace helmsman::planner::detail

#pragma once
// Local search over the face choices of the tight model, for any obstacle (rectangles
// passed once, convex polygons, moving vessels): with every binary fixed the MILP is an
// LP, so a face assignment is a plan with an exact cost. Per obstacle the units (segments
// k -> k+1) form a sequence of face choices; a move shifts where the sequence switches
// faces by one step (one switch, one obstacle's whole schedule, or every obstacle's at
// once), or flips the side a rectangle is passed on; at a local optimum of these, one
// obstacle's faces are picked afresh from the LP path without it (ruin and recreate). Each move is
// one warm-started dual simplex on one loaded LP without the binaries: the model's rows free of
// them (speed, acceleration, costs, cuts) and every face as a plain half-plane row, switched on and
// off through its lower bound (the big-M rows would keep the LP 6x larger and slower).

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "formulation.hpp"

namespace helmsman::planner::detail {

struct FacePlan {
  std::vector<double> binaries;  // values of every column (the binaries are what counts)
  std::vector<geometry::Vec2> positions;
  double objective = 0.0;
};

class FaceDescent {
 public:
  FaceDescent(const PlanningProblem& problem, const Formulated& model);
  ~FaceDescent();
  FaceDescent(const FaceDescent&) = delete;
  FaceDescent& operator=(const FaceDescent&) = delete;

  // The LP of the faces the path clears best (assignment_for); nullopt if infeasible.
  std::optional<FacePlan> evaluate(const std::vector<geometry::Vec2>& path);
  // First-improvement moves from `start` until none pays, `late()` or `max_lps` LPs. A
  // move's LP that needs more than `move_iterations` simplex iterations counts as not
  // paying: a good move is a few pivots from its parent's basis, an infeasible one often
  // takes hundreds to prove so.
  FacePlan descend(FacePlan start, const std::function<bool()>& late, int max_lps,
                   int move_iterations);
  int lps() const { return lps_; }

 private:
  struct Track;
  struct FaceRow {
    int row = 0;
    double offset = 0.0;
  };
  // The LP of the faces the binaries enforce, none of obstacle `ignored`'s.
  std::optional<FacePlan> solve(const std::vector<double>& binaries, int ignored = -1);
  std::optional<FacePlan> recreated(const FacePlan& from, int obstacle);
  std::optional<FacePlan> recreate_round(const FacePlan& best, const std::function<bool()>& late);
  std::vector<std::vector<double>> moves(const std::vector<double>& binaries) const;
  void build_face_lp(const PlanningProblem& problem);
  std::vector<FaceRow> face_rows(const std::vector<geometry::HalfPlane>& per_endpoint,
                                 const std::vector<int>& endpoints);
  void switch_rows(const std::vector<FaceRow>& rows, bool on, std::vector<char>& wanted) const;

  const Formulated& f_;
  std::vector<Track> tracks_;
  LinearModel lp_model_;
  // unit_rows_[unit][face], pass_rows_[pass][group][unit]: the half-plane rows.
  std::vector<std::vector<std::vector<FaceRow>>> unit_rows_;
  std::vector<std::array<std::vector<std::vector<FaceRow>>, 4>> pass_rows_;
  std::vector<double> row_offset_;
  std::vector<char> row_on_;  // rows currently enforced in the session
  std::unique_ptr<LpSession> lp_;
  std::size_t obstacles_ = 0;
  int lps_ = 0;
};

}  // namespace helmsman::planner::detail

#include "face_descent.hpp"

#include <algorithm>
#include <cmath>

namespace helmsman::planner::detail {

using geometry::Vec2;

namespace {

constexpr int kNoFace = -1;
constexpr double kSameNormal = 0.999;
constexpr int kUnlimitedIterations = 1'000'000;  // cos of the angle within which two faces are one

// Index of the obstacle face whose outward normal matches (faces translate, never turn).
int face_id(const std::vector<geometry::HalfPlane>& faces, Vec2 normal) {
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (dot(faces[i].normal, normal) > kSameNormal) return static_cast<int>(i);
  }
  return kNoFace;
}

}  // namespace

// One obstacle's choices in step order: general units (face ids) or a pass (0 in front,
// 1 beside, 2 behind, through its past_front / past_back columns).
struct FaceDescent::Track {
  const PassOnce* pass = nullptr;
  std::vector<const ObstacleUnit*> units;
  std::vector<std::vector<int>> ids;  // general: per unit, per face
  std::vector<int> first_step;        // per slot: its first endpoint

  int slots() const { return static_cast<int>(first_step.size()); }
  bool adjacent(int a, int b) const { return std::abs(first_step[a] - first_step[b]) == 1; }

  int state(const std::vector<double>& v, int slot) const {
    if (pass) {
      return static_cast<int>(std::lround(v[pass->past_front[slot]]) +
                              std::lround(v[pass->past_back[slot]]));
    }
    const ObstacleUnit& u = *units[slot];
    for (std::size_t face = 0; face < u.faces.size(); ++face) {
      if (u.binaries[face] < 0 || v[u.binaries[face]] > 0.5) return ids[slot][face];
    }
    return kNoFace;
  }

  // Sets the slot to the state if the model allows it there; false otherwise.
  bool set(std::vector<double>& v, int slot, int state, const LinearModel& m) const {
    if (pass) {
      const auto fits = [&](int column, double value) {
        return m.col_lo()[column] <= value && value <= m.col_hi()[column];
      };
      const double front = state >= 1 ? 1.0 : 0.0, back = state >= 2 ? 1.0 : 0.0;
      if (!fits(pass->past_front[slot], front) || !fits(pass->past_back[slot], back)) return false;
      v[pass->past_front[slot]] = front;
      v[pass->past_back[slot]] = back;
      return true;
    }
    const ObstacleUnit& u = *units[slot];
    const auto it = std::find(ids[slot].begin(), ids[slot].end(), state);
    if (it == ids[slot].end()) return false;
    const auto chosen = static_cast<std::size_t>(it - ids[slot].begin());
    for (std::size_t face = 0; face < u.faces.size(); ++face) {
      if (u.binaries[face] >= 0) v[u.binaries[face]] = face == chosen ? 1.0 : 0.0;
    }
    return true;
  }

  // Every slot takes the state of the slot `shift` steps earlier (later switches for +1).
  void shift(std::vector<double>& v, const std::vector<double>& from, int shift,
             const LinearModel& m) const {
    for (int s = 0; s < slots(); ++s) {
      const int source = s - shift;
      if (source < 0 || source >= slots() || !adjacent(s, source)) continue;
      set(v, s, state(from, source), m);
    }
  }
};

FaceDescent::FaceDescent(const PlanningProblem& p, const Formulated& f) : f_(f) {
  ModelOptions plain;  // only the normals are compared, which no option changes
  for (const PassOnce& pass : f.passes) {
    Track t;
    t.pass = &pass;
    for (const auto& ends : pass.endpoints) t.first_step.push_back(ends.front());
    tracks_.push_back(std::move(t));
  }
  std::vector<int> track_of(p.obstacles.size(), -1);
  for (const ObstacleUnit& u : f.units) {
    if (track_of[u.obstacle] < 0) {
      track_of[u.obstacle] = static_cast<int>(tracks_.size());
      tracks_.emplace_back();
    }
    Track& t = tracks_[track_of[u.obstacle]];
    const auto faces = faces_at_time(p, p.obstacles[u.obstacle], 0.0, plain);
    std::vector<int> ids;
    for (const auto& face : u.faces) ids.push_back(face_id(faces, face.front().normal));
    t.units.push_back(&u);
    t.ids.push_back(std::move(ids));
    t.first_step.push_back(u.endpoints.front());
  }
  build_face_lp(p);
  lp_ = std::make_unique<LpSession>(lp_model_);
  obstacles_ = p.obstacles.size();
}

// Same columns (the binaries fixed at 0, unused); the rows without a binary; the faces.
void FaceDescent::build_face_lp(const PlanningProblem&) {
  const LinearModel& m = f_.model;
  for (int c = 0; c < m.columns(); ++c) {
    const bool integer = m.is_integer()[c];
    lp_model_.add_column(integer ? 0.0 : m.col_lo()[c], integer ? 0.0 : m.col_hi()[c], m.cost()[c],
                         false);
  }
  std::vector<std::vector<Term>> rows(m.rows());
  std::vector<char> has_binary(m.rows(), 0);
  for (std::size_t e = 0; e < m.entry_row().size(); ++e) {
    const int r = m.entry_row()[e], c = m.entry_col()[e];
    rows[r].push_back({c, m.entry_value()[e]});
    if (m.is_integer()[c]) has_binary[r] = 1;
  }
  for (int r = 0; r < m.rows(); ++r) {
    if (!has_binary[r]) lp_model_.add_row(rows[r], m.row_lo()[r], m.row_hi()[r]);
  }
  row_offset_.assign(lp_model_.rows(), 0.0);
  for (const ObstacleUnit& u : f_.units) {
    std::vector<std::vector<FaceRow>> per_face;
    for (const auto& face : u.faces) per_face.push_back(face_rows(face, u.endpoints));
    unit_rows_.push_back(std::move(per_face));
  }
  for (const PassOnce& pass : f_.passes) {
    std::array<std::vector<std::vector<FaceRow>>, 4> groups;
    for (int g = 0; g < 4; ++g) {
      for (std::size_t u = 0; u < pass.endpoints.size(); ++u) {
        groups[g].push_back(face_rows(pass.faces[g][u], pass.endpoints[u]));
      }
    }
    pass_rows_.push_back(std::move(groups));
  }
  row_on_.assign(lp_model_.rows(), 1);  // the rows free of binaries stay as they are
  for (const auto& per_face : unit_rows_) {
    for (const auto& rows_of_face : per_face) {
      for (const FaceRow& fr : rows_of_face) row_on_[fr.row] = 0;
    }
  }
  for (const auto& groups : pass_rows_) {
    for (const auto& group : groups) {
      for (const auto& unit : group) {
        for (const FaceRow& fr : unit) row_on_[fr.row] = 0;
      }
    }
  }
}

// dot(n, p_k) >= offset per endpoint, added switched off (lower bound -inf).
std::vector<FaceDescent::FaceRow> FaceDescent::face_rows(
    const std::vector<geometry::HalfPlane>& per_endpoint, const std::vector<int>& endpoints) {
  std::vector<FaceRow> out;
  for (std::size_t e = 0; e < endpoints.size(); ++e) {
    const int k = endpoints[e];
    const geometry::HalfPlane& h = per_endpoint[e];
    const int row = lp_model_.rows();
    lp_model_.add_row({{f_.x[k], h.normal.x}, {f_.y[k], h.normal.y}}, -kInf, kInf);
    out.push_back({row, h.offset});
    row_offset_.resize(lp_model_.rows(), 0.0);
    row_offset_[row] = h.offset;
  }
  return out;
}

void FaceDescent::switch_rows(const std::vector<FaceRow>& rows, bool on,
                              std::vector<char>& wanted) const {
  for (const FaceRow& fr : rows) wanted[fr.row] = on ? 1 : 0;
}

FaceDescent::~FaceDescent() = default;

std::optional<FacePlan> FaceDescent::solve(const std::vector<double>& binaries, int ignored) {
  std::vector<char> wanted = row_on_;
  for (std::size_t i = 0; i < f_.units.size(); ++i) {
    const ObstacleUnit& u = f_.units[i];
    for (std::size_t face = 0; face < u.faces.size(); ++face) {
      const bool on =
          u.obstacle != ignored && (u.binaries[face] < 0 || binaries[u.binaries[face]] > 0.5);
      switch_rows(unit_rows_[i][face], on, wanted);
    }
  }
  for (std::size_t i = 0; i < f_.passes.size(); ++i) {
    const PassOnce& pass = f_.passes[i];
    const bool left = binaries[pass.left] > 0.5;
    for (std::size_t u = 0; u < pass.endpoints.size(); ++u) {
      const long state =
          std::lround(binaries[pass.past_front[u]]) + std::lround(binaries[pass.past_back[u]]);
      const int group = pass.obstacle == ignored ? -1
                        : state == 0             ? 0
                        : state == 2             ? 3
                        : left                   ? 1
                                                 : 2;
      for (int g = 0; g < 4; ++g) switch_rows(pass_rows_[i][g][u], g == group, wanted);
    }
  }
  for (int r = 0; r < lp_model_.rows(); ++r) {
    if (wanted[r] == row_on_[r]) continue;
    lp_->set_row_lower(r, wanted[r] ? row_offset_[r] : -kInf);
  }
  row_on_ = std::move(wanted);
  ++lps_;
  const SolveOutcome out = lp_->resolve();
  if (out.result != SolveResult::kOptimal) return std::nullopt;
  return FacePlan{binaries, positions_of(f_, out.values), out.objective};
}

// Ruin and recreate: the LP without one obstacle, whose faces are then picked again from
// where that path runs (the faces it clears best), the others kept.
std::optional<FacePlan> FaceDescent::recreated(const FacePlan& from, int obstacle) {
  const auto relaxed = solve(from.binaries, obstacle);
  if (!relaxed) return std::nullopt;
  const std::vector<double> picked = assignment_for(f_, relaxed->positions);
  std::vector<double> binaries = from.binaries;
  for (const ObstacleUnit& u : f_.units) {
    if (u.obstacle != obstacle) continue;
    for (const int b : u.binaries) {
      if (b >= 0) binaries[b] = picked[b];
    }
  }
  for (const PassOnce& pass : f_.passes) {
    if (pass.obstacle != obstacle) continue;
    binaries[pass.left] = picked[pass.left];
    for (const int c : pass.past_front) binaries[c] = picked[c];
    for (const int c : pass.past_back) binaries[c] = picked[c];
  }
  if (binaries == from.binaries) return std::nullopt;
  return solve(binaries);
}

std::optional<FacePlan> FaceDescent::evaluate(const std::vector<Vec2>& path) {
  if (static_cast<int>(path.size()) != static_cast<int>(f_.x.size())) return std::nullopt;
  return solve(assignment_for(f_, path));
}

std::vector<std::vector<double>> FaceDescent::moves(const std::vector<double>& v) const {
  const LinearModel& m = f_.model;
  std::vector<std::vector<double>> out;
  for (const int shift : {1, -1}) {  // the whole schedule early or late
    std::vector<double> all = v;
    for (const Track& t : tracks_) t.shift(all, v, shift, m);
    out.push_back(std::move(all));
  }
  for (const Track& t : tracks_) {
    for (const int shift : {1, -1}) {  // one obstacle's schedule
      std::vector<double> one = v;
      t.shift(one, v, shift, m);
      out.push_back(std::move(one));
    }
    for (int s = 0; s + 1 < t.slots(); ++s) {  // one switch by one step
      const int a = t.state(v, s), b = t.state(v, s + 1);
      if (a == b || !t.adjacent(s, s + 1)) continue;
      std::vector<double> later = v, earlier = v;
      if (t.set(later, s + 1, a, m)) out.push_back(std::move(later));
      if (t.set(earlier, s, b, m)) out.push_back(std::move(earlier));
    }
    if (t.pass && m.col_lo()[t.pass->left] != m.col_hi()[t.pass->left]) {  // the other side
      std::vector<double> flipped = v;
      flipped[t.pass->left] = 1.0 - std::round(v[t.pass->left]);
      out.push_back(std::move(flipped));
    }
  }
  std::erase_if(out, [&](const std::vector<double>& c) { return c == v; });
  return out;
}

// The first obstacle whose faces picked afresh pay (ruin and recreate), if any.
std::optional<FacePlan> FaceDescent::recreate_round(const FacePlan& best,
                                                    const std::function<bool()>& late) {
  const double gain = 1e-9 * std::max(1.0, std::abs(best.objective));
  for (std::size_t o = 0; o < obstacles_ && !(late && late()); ++o) {
    auto again = recreated(best, static_cast<int>(o));
    if (again && again->objective < best.objective - gain) return again;
  }
  return std::nullopt;
}

FacePlan FaceDescent::descend(FacePlan best, const std::function<bool()>& late, int max_lps,
                              int move_iterations) {
  lp_->set_iteration_limit(move_iterations);
  // Recreating obstacles first: its big steps are where a seed's faces are far off.
  for (auto r = recreate_round(best, late); r; r = recreate_round(best, late)) best = std::move(*r);
  std::size_t next = 0, unimproved = 0;
  const int budget = lps_ + max_lps;
  for (auto candidates = moves(best.binaries); !candidates.empty();) {
    if (unimproved >= candidates.size() || lps_ >= budget || (late && late())) break;
    const std::size_t i = next++ % candidates.size();
    auto r = solve(candidates[i]);
    const double gain = 1e-9 * std::max(1.0, std::abs(best.objective));
    if (r && r->objective < best.objective - gain) {
      best = std::move(*r);
      candidates = moves(best.binaries);
      next = i, unimproved = 0;
      continue;
    }
    ++unimproved;
    if (unimproved < candidates.size()) continue;
    // A local optimum of the moves: one obstacle's faces picked afresh, or the faces its
    // own path clears best, may differ.
    auto repicked = recreate_round(best, late);
    if (!repicked) repicked = solve(assignment_for(f_, best.positions));
    if (repicked && repicked->objective < best.objective - gain) {
      best = std::move(*repicked);
      candidates = moves(best.binaries);
      next = 0, unimproved = 0;
    }
  }
  lp_->set_iteration_limit(kUnlimitedIterations);
  return best;
}

}  // namespace helmsman::planner::detail

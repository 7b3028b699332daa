// Solving a BML block's sync references and constraints before it starts
// (docs/bml.md, "Scheduling"). Every behaviour has a fixed timing (its syncs'
// offsets from its start) except gaze and wait, whose hold stretches; so a
// tie places a behaviour, and ties are propagated from what is placed to
// what is not, as BML realizers of the SmartBody family do.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "vh/runtime/bml.h"

namespace vh::runtime {
namespace {

// Two times closer than this are the same, seconds.
constexpr double kSame = 1e-6;
// Passes over the before/after constraints before they are called infeasible.
constexpr int kOrderPasses = 8;

std::string secs(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", t);
  return buf;
}

struct Point {
  int behaviour = -1;  // -1: an absolute block time
  std::string sync;
  double offset = 0.0;
  SourceLoc loc;
  std::string text;
};

// lhs + 0 = rhs (rhs.offset included); from a sync attribute or a
// <synchronize>, whose ties may be read either way.
struct Tie {
  Point lhs, rhs;
};

class Solver {
 public:
  Solver(const BmlBlock& block, const std::vector<BmlTiming>& timings) : block_(block) {
    out_.timing = timings;
    out_.start.assign(block.behaviours.size(), 0.0);
    placed_.assign(block.behaviours.size(), false);
    tied_.assign(block.behaviours.size(), false);
    stretched_.assign(block.behaviours.size(), false);
    out_.start_anchor.assign(block.behaviours.size(), -1);
    out_.end_anchor.assign(block.behaviours.size(), -1);
  }

  BmlSchedule solve();

 private:
  const std::string& name(int b) const { return block_.behaviours[static_cast<std::size_t>(b)].id; }
  int find(const std::string& id) const {
    for (std::size_t i = 0; i < block_.behaviours.size(); ++i)
      if (block_.behaviours[i].id == id) return static_cast<int>(i);
    return -1;
  }
  Point point(const BmlRef& r) const {
    Point p{-1, r.sync, r.offset, r.loc, r.text};
    if (r.behaviour.empty()) return p;
    p.behaviour = find(r.behaviour);
    if (p.behaviour < 0) throw InputError(r.loc, "'" + r.text + "' refers to no behaviour '" + r.behaviour + "' in block '" + block_.id + "'");
    if (!out_.timing[static_cast<std::size_t>(p.behaviour)].offset(r.sync))
      throw InputError(r.loc, "'" + r.text + "': " + block_.behaviours[static_cast<std::size_t>(p.behaviour)].element +
                                  " '" + r.behaviour + "' has no sync point '" + r.sync + "'");
    return p;
  }
  // Block time of a point whose behaviour is placed (offset excluded).
  double time_of(const Point& p) const {
    if (p.behaviour < 0) return 0.0;
    const auto b = static_cast<std::size_t>(p.behaviour);
    return out_.start[b] + *out_.timing[b].offset(p.sync);
  }
  bool known(const Point& p) const { return p.behaviour < 0 || placed_[static_cast<std::size_t>(p.behaviour)]; }
  // The behaviour whose measured end `p` is, or inherits its place from
  // (-1: none).
  int anchor_of(const Point& p) const {
    if (p.behaviour < 0) return -1;
    const auto b = static_cast<std::size_t>(p.behaviour);
    if (out_.timing[b].measured_end && (p.sync == "relax" || p.sync == "end")) return p.behaviour;
    return out_.start_anchor[b];
  }
  // Places `p`'s behaviour so that p happens at block time t (from `from`).
  void place(const Point& p, double t, const Point& from) {
    const auto b = static_cast<std::size_t>(p.behaviour);
    out_.start[b] = t - *out_.timing[b].offset(p.sync);
    out_.start_anchor[b] = anchor_of(from);
    placed_[b] = true;
  }
  // p's behaviour is placed but p is not at t: stretch a gaze or wait whose
  // relax or end is tied, once; otherwise the tie cannot hold.
  void reconcile(const Point& p, double t, const Point& other) {
    if (std::abs(time_of(p) - t) < kSame) return;
    const auto b = static_cast<std::size_t>(p.behaviour);
    BmlTiming& tm = out_.timing[b];
    const bool tail = p.sync == "relax" || p.sync == "end";
    if (tm.stretchable && tail && !stretched_[b]) {
      const double delta = t - time_of(p);
      const double ready = tm.offset("ready").value_or(0.0);
      if (*tm.offset(p.sync) + delta >= ready - kSame) {
        for (auto& [s, off] : tm.syncs)
          if (s == "relax" || s == "end") off += delta;
        stretched_[b] = true;
        out_.end_anchor[b] = anchor_of(other);
        return;
      }
    }
    std::string a = name(p.behaviour) + ":" + p.sync;
    std::string o = other.behaviour < 0 ? secs(other.offset) : name(other.behaviour) + ":" + other.sync;
    throw InputError(p.loc, "cannot schedule block '" + block_.id + "': " + a + " would have to be at " + secs(t) +
                                " to meet " + o + ", but " + block_.behaviours[b].element + " '" + name(p.behaviour) +
                                "' puts it at " + secs(time_of(p)) + " (its timing is fixed)");
  }
  bool propagate(const Tie& t);

  const BmlBlock& block_;
  BmlSchedule out_;
  std::vector<Tie> ties_;
  std::vector<bool> placed_, tied_, stretched_;
};

// One tie: place the unplaced side from the placed one, or check both.
bool Solver::propagate(const Tie& t) {
  const bool l = known(t.lhs), r = known(t.rhs);
  if (!l && !r) return false;
  if (l && r) {
    if (t.lhs.behaviour >= 0) reconcile(t.lhs, time_of(t.rhs) + t.rhs.offset - t.lhs.offset, t.rhs);
    else if (t.rhs.behaviour >= 0) reconcile(t.rhs, time_of(t.lhs) + t.lhs.offset - t.rhs.offset, t.lhs);
    return false;
  }
  if (r) place(t.lhs, time_of(t.rhs) + t.rhs.offset - t.lhs.offset, t.rhs);
  else place(t.rhs, time_of(t.lhs) + t.lhs.offset - t.rhs.offset, t.lhs);
  return true;
}

BmlSchedule Solver::solve() {
  const int n = static_cast<int>(block_.behaviours.size());
  std::vector<bool> has_attr(static_cast<std::size_t>(n), false);
  for (int i = 0; i < n; ++i) {
    const BmlBehaviour& b = block_.behaviours[static_cast<std::size_t>(i)];
    for (const auto& [sync, ref] : b.syncs) {
      Point lhs{i, sync, 0.0, ref.loc, b.id + ":" + sync};
      if (!out_.timing[static_cast<std::size_t>(i)].offset(sync))
        throw InputError(ref.loc, b.element + " '" + b.id + "' has no sync point '" + sync + "'");
      Point rhs = point(ref);
      if (rhs.behaviour == i) throw InputError(ref.loc, "'" + b.id + ":" + sync + "' refers to its own behaviour");
      ties_.push_back({lhs, rhs});
      has_attr[static_cast<std::size_t>(i)] = true;
    }
  }
  for (const BmlConstraint& c : block_.constraints) {
    if (c.kind != BmlConstraint::Kind::Synchronize) continue;
    Point anchor = c.ref ? point(*c.ref) : point(c.syncs.front());
    for (std::size_t k = c.ref ? 0 : 1; k < c.syncs.size(); ++k) ties_.push_back({point(c.syncs[k]), anchor});
  }
  for (const Tie& t : ties_)
    for (const Point* p : {&t.lhs, &t.rhs})
      if (p->behaviour >= 0) tied_[static_cast<std::size_t>(p->behaviour)] = true;

  // Propagate; when stuck, the first behaviour (in the block's order) whose
  // own attributes tie it to nothing starts with the block.
  while (true) {
    bool progress = true;
    while (progress) {
      progress = false;
      for (const Tie& t : ties_) progress = propagate(t) || progress;
    }
    int seed = -1;
    for (int i = 0; i < n && seed < 0; ++i)
      if (!placed_[static_cast<std::size_t>(i)] && !has_attr[static_cast<std::size_t>(i)]) seed = i;
    if (seed < 0) break;
    out_.start[static_cast<std::size_t>(seed)] = 0.0;
    placed_[static_cast<std::size_t>(seed)] = true;
  }
  std::vector<std::string> cycle;
  for (int i = 0; i < n; ++i)
    if (!placed_[static_cast<std::size_t>(i)]) cycle.push_back(name(i));
  if (!cycle.empty()) {
    std::string names;
    for (const std::string& s : cycle) names += (names.empty() ? "" : ", ") + s;
    throw InputError(block_.behaviours[static_cast<std::size_t>(find(cycle.front()))].loc,
                     "cannot schedule block '" + block_.id + "': the sync references of " + names +
                         " form a cycle; nothing fixes when they happen");
  }
  // Every tie once more, now that all are placed (a second tie of a
  // behaviour placed by the first is checked here).
  for (const Tie& t : ties_) propagate(t);

  // before / after: the listed syncs come before (after) ref. A behaviour
  // tied to nothing may move later to meet one; anything else is infeasible.
  for (int pass = 0; pass <= kOrderPasses; ++pass) {
    bool moved = false;
    for (const BmlConstraint& c : block_.constraints) {
      if (c.kind == BmlConstraint::Kind::Synchronize) continue;
      const Point ref = point(*c.ref);
      for (const BmlRef& sr : c.syncs) {
        const Point s = point(sr);
        const double ts = time_of(s) + s.offset, tr = time_of(ref) + ref.offset;
        const bool before = c.kind == BmlConstraint::Kind::Before;
        if (before ? ts <= tr + kSame : ts >= tr - kSame) continue;
        // The side that happens too early moves later, if it may.
        const Point& late = before ? ref : s;
        const double by = before ? ts - tr : tr - ts;
        if (pass < kOrderPasses && late.behaviour >= 0 && !tied_[static_cast<std::size_t>(late.behaviour)]) {
          out_.start[static_cast<std::size_t>(late.behaviour)] += by;
          moved = true;
          continue;
        }
        const std::string sn = s.behaviour < 0 ? secs(s.offset) : name(s.behaviour) + ":" + s.sync;
        const std::string rn = ref.behaviour < 0 ? secs(ref.offset) : name(ref.behaviour) + ":" + ref.sync;
        throw InputError(c.loc, "cannot schedule block '" + block_.id + "': " + sn + " (at " + secs(ts) +
                                    ") must come " + (before ? "before " : "after ") + rn + " (at " + secs(tr) +
                                    "), and their sync references fix both");
      }
    }
    if (!moved) break;
  }

  // Nothing starts before the block: a stroke tied to the first word needs
  // its preparation first, so the whole block starts that much later.
  double earliest = 0.0;
  for (double s : out_.start) earliest = std::min(earliest, s);
  if (earliest < -kSame) {
    for (double& s : out_.start) s -= earliest;
    out_.warnings.push_back("the block's behaviours start " + secs(-earliest) +
                            " later than their references say, so that none starts before the block");
  }
  return std::move(out_);
}

}  // namespace

BmlSchedule schedule_bml(const BmlBlock& block, const std::vector<BmlTiming>& timings) {
  return Solver(block, timings).solve();
}

}  // namespace vh::runtime

#include "engine/crossseed/cross_seed.h"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <set>

#include "engine/pipeline/local_solve.h"
#include "engine/pipeline/search_score.h"
#include "engine/pipeline/winner.h"
#include "engine/spec/design.h"
#include "engine/spec/run_keys.h"
#include "engine/store/run_queue.h"

namespace jumpsweep::crossseed {
namespace {

double ValueOf(const store::Winner& w) { return w.performance ? *w.performance : -INFINITY; }

// One run's pass: replays, polishes, and the better winner if any.
// `specs`: every run of the sweep by key (a co-design run replays a donor's
// motion at the donor's own design values, clamped into its bounds).
store::CrossSeedRecord CrossSeedRun(const SweepRun& run, const store::Winner& self,
                                    const std::vector<const store::Winner*>& donors, int pass,
                                    const CrossSeedOptions& opt,
                                    const std::map<std::string, const RunSpec*>& specs) {
  const auto t0 = std::chrono::steady_clock::now();
  store::CrossSeedRecord rec;
  rec.run_key = run.key;
  rec.pass = pass;
  rec.before = self;
  rec.after = self;
  const RunSpec& spec = run.spec;
  // Replays are judged as the run's own rows are: on the final ladder h .. h/64.
  const ScoreContext ctx(spec, FinalLadder());
  // Where a donor's winner sits: at the design it was judged with (a
  // co-design donor's winner design, else its own fixed design), clamped
  // into this run's bounds.
  const auto donor_design = [&](const store::Winner* d) {
    if (spec.design.empty()) return std::vector<double>{};
    const auto it = specs.find(d->key);
    if (it == specs.end()) return NominalDesign(spec);
    const RunSpec& donor = *it->second;
    return DesignOfDonor(spec, d->design.empty() ? donor : ApplyDesignValues(donor, d->design));
  };
  // A replay's value is its J_perf at h, the final ladder's first step, so
  // every donor is first simulated at h alone, and the donors are judged on
  // the final ladder best value first (ties by donor order: sweep order)
  // until `polish` of them are feasible: the replays polished are those of
  // judging every donor and sorting the feasible ones, for a few final
  // judgements (127 simulations at h each) instead of one per donor.
  const ScoreContext at_h(spec, std::vector<int>{1});
  struct Offer {
    const store::Winner* donor;
    std::vector<double> x, design;  // design: where the replay sits (co-design)
    double value;                   // J_perf at h, m
  };
  std::vector<Offer> offers;
  for (const store::Winner* d : donors) {
    if (d->free_points.size() != static_cast<size_t>(3 * spec.sim.layout.num_free)) continue;
    if (d->free_points == self.free_points) continue;
    ++rec.replays;
    std::vector<double> x = d->free_points;
    const std::vector<double> design = donor_design(d);
    for (size_t i = 0; i < design.size(); ++i) x.push_back(ToSearchUnits(ctx.design[i], design[i]));
    const double value = ScoreMotion(at_h, x).performance;
    offers.push_back({d, std::move(x), design, value});
  }
  std::stable_sort(offers.begin(), offers.end(), [](const Offer& a, const Offer& b) { return a.value > b.value; });
  std::vector<const Offer*> feasible;  // best first, at most `polish`
  for (const Offer& o : offers) {
    if (static_cast<int>(feasible.size()) >= opt.polish) break;
    if (ScoreMotion(ctx, o.x).feasible) feasible.push_back(&o);
  }
  rec.feasible_replays = static_cast<int>(feasible.size());
  std::vector<StartResult> rows;
  for (const Offer* o : feasible) {
    const store::Winner* d = o->donor;
    StartResult replay = ReplayCandidate(spec, d->free_points, static_cast<int>(rows.size()), o->design);
    replay.origin = StartOrigin::kCrossSeed;
    replay.guess = "replay of " + d->key.substr(0, 12);
    replay.donor_key = d->key;
    replay.pass = pass;
    rows.push_back(replay);
    StartResult polished = PolishCandidate(spec, d->free_points, static_cast<int>(rows.size()),
                                           "replay of " + d->key.substr(0, 12), o->design);
    polished.origin = StartOrigin::kCrossSeed;
    polished.donor_key = d->key;
    polished.pass = pass;
    rows.push_back(polished);
    ++rec.polished;
  }
  int best = -1;
  for (const StartResult& s : rows) {
    if (s.status == RunStatus::kOk && (best < 0 || s.performance > rows[best].performance)) best = s.index;
  }
  if (best >= 0 && rows[best].performance > ValueOf(self) + opt.tolerance_m) {
    rec.improved = true;
    rec.donor_key = rows[best].donor_key;
    rec.after.performance = rows[best].performance;
    rec.after.free_points = rows[best].free_points;
    rec.after.design = rows[best].design;
    rec.after.status = RunStatus::kOk;
    RunResult& r = rec.result;
    r.status = RunStatus::kOk;
    r.best_start = best;
    r.starts = std::move(rows);
    FillWinner(spec, &r);
  }
  rec.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rec;
}

}  // namespace

std::string GroupKey(const nlohmann::json& canonical) {
  nlohmann::json j = canonical;
  for (auto it = canonical.begin(); it != canonical.end(); ++it) {
    const RunKeyDef* def = FindRunKey(it.key());
    if (def && def->role != KeyRole::kMotion) j.erase(it.key());
  }
  return j.dump();
}

CrossSeedReport CrossSeed(store::Store& db, const std::string& sweep, const std::vector<SweepRun>& runs,
                          const CrossSeedOptions& opt, const std::atomic<bool>* stop) {
  CrossSeedReport rep;
  // Every run must be finished: a pass replays every run's winner.
  std::vector<std::string> keys;
  for (const SweepRun& r : runs) keys.push_back(r.key);
  int unfinished = 0;
  for (const auto& [k, st] : store::RunQueue(db).Statuses(keys)) unfinished += !IsFinished(st);
  if (unfinished > 0) {
    rep.skipped = std::to_string(unfinished) + " run(s) of the sweep are not finished";
    return rep;
  }
  const std::string host = opt.host;
  store::CrossSeedLog seed_log(db);
  if (!seed_log.Claim(sweep, host, opt.pid, opt.lease_s)) {
    rep.skipped = "another process is cross-seeding this sweep";
    return rep;
  }
  std::map<std::string, const SweepRun*> run_of;
  std::map<std::string, const RunSpec*> spec_of;
  for (const SweepRun& r : runs) run_of[r.key] = &r, spec_of[r.key] = &r.spec;
  const int jobs = std::max(opt.jobs, 1);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, jobs);
  tbb::task_arena arena(jobs);
  std::mutex db_mutex;
  const auto [last, last_gain] = seed_log.LastPass(sweep);
  rep.passes = last;
  // A finished pass that improved nothing: converged (in an earlier
  // process), unless runs joined the sweep after it (a sweep file that grew):
  // then every run's winner is replayed on every other once more.
  bool everyone = last > 0;
  if (everyone) {
    const std::vector<std::string> done_last = seed_log.Done(sweep, last);
    const std::set<std::string> had(done_last.begin(), done_last.end());
    for (const std::string& k : keys) everyone = everyone && had.count(k);
  }
  rep.converged = everyone && last_gain <= 0;
  if (last > 0 && !everyone && opt.log) {
    *opt.log << "cross-seeding: runs joined the sweep after pass " << last << ": cross-seeding again\n";
  }
  for (int pass = last + 1; !rep.converged && pass <= opt.max_passes; ++pass) {
    const std::vector<store::Winner> frozen = seed_log.FrozenWinners(sweep, pass - 1);
    std::map<std::string, std::vector<const store::Winner*>> group;
    for (const store::Winner& w : frozen) {
      if (run_of.count(w.key)) group[GroupKey(run_of.at(w.key)->canonical)].push_back(&w);
    }
    const std::vector<std::string> done_list = seed_log.Done(sweep, pass);
    const std::set<std::string> done(done_list.begin(), done_list.end());
    std::vector<const store::Winner*> todo;
    for (const store::Winner& w : frozen) {
      if (!done.count(w.key) && run_of.count(w.key)) todo.push_back(&w);
    }
    if (opt.log) {
      *opt.log << "cross-seed pass " << pass << ": " << todo.size() << " run(s) to do, "
               << done.size() << " done before\n" << std::flush;
    }
    arena.execute([&] {
      tbb::parallel_for(0, static_cast<int>(todo.size()), [&](int i) {
        if (stop && stop->load()) return;
        const store::Winner& self = *todo[i];
        const SweepRun& run = *run_of.at(self.key);
        store::CrossSeedRecord rec;
        if (self.status != RunStatus::kOk && self.status != RunStatus::kInfeasible) {
          rec.run_key = self.key;  // not a target: recorded as done, unchanged
          rec.pass = pass;
          rec.before = rec.after = self;
        } else {
          std::vector<const store::Winner*> donors;
          for (const store::Winner* d : group.at(GroupKey(run.canonical))) {
            if (d->key != self.key) donors.push_back(d);
          }
          rec = CrossSeedRun(run, self, donors, pass, opt, spec_of);
        }
        rec.sweep = sweep;
        std::lock_guard<std::mutex> lock(db_mutex);
        seed_log.Write(rec);
        seed_log.Claim(sweep, host, opt.pid, opt.lease_s);  // renew
        if (rec.improved) ++rep.improved;
      });
    });
    if (stop && stop->load()) {
      rep.interrupted = true;
      seed_log.Release(sweep, host, opt.pid);
      return rep;
    }
    // The pass is complete: summarize it from its rows.
    const std::vector<store::Winner> after = seed_log.FrozenWinners(sweep, pass);
    int improved_runs = 0;
    double max_gain = 0;
    for (size_t i = 0; i < after.size(); ++i) {
      const double gain = ValueOf(after[i]) - ValueOf(frozen[i]);
      if (gain > 0) {
        ++improved_runs;
        max_gain = std::max(max_gain, std::isfinite(gain) ? gain : 1e9);
      }
    }
    seed_log.WritePass(sweep, pass, improved_runs, max_gain);
    rep.passes = pass;
    if (opt.log) {
      *opt.log << "cross-seed pass " << pass << ": " << improved_runs << " run(s) improved, largest gain "
               << (max_gain >= 1e9 ? std::string("(first feasible)") : std::to_string(max_gain * 1000) + " mm")
               << "\n" << std::flush;
    }
    rep.converged = improved_runs == 0;
  }
  seed_log.Release(sweep, host, opt.pid);
  return rep;
}

}  // namespace jumpsweep::crossseed

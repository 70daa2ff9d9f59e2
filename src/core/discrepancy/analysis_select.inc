// Part of analysis.cpp (included at its end, same translation unit): the pipeline's run, the
// locate step, screening and selection, and the refit.

namespace regolith::discrepancy {
namespace {

std::string pct(double x) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(std::fabs(x) < 0.1 ? 1 : 0);
  s << 100 * std::fabs(x);
  return s.str() + " %";
}
std::string fixed(double x, int d) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(d);
  s << x;
  return s.str();
}
std::string pretty(const std::string& observable) {
  std::string s = observable;
  for (const char* suf : {"_pa", "_1_s", "_deg", "_m_s2", "_m"})
    if (s.size() > std::string(suf).size() && s.compare(s.size() - std::string(suf).size(), std::string::npos, suf) == 0)
      s.resize(s.size() - std::string(suf).size());
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

void Pipeline::locate() {
  // trends of z per observable over the condition variables that vary
  const std::vector<std::pair<std::string, bool>> vars = a_.trend_variables();
  std::ostringstream sentence;
  int deviating = 0;
  double chi2 = 0;
  int n = 0;
  for (const ResidualRow& r : res_.before)
    if (std::isfinite(r.z)) {
      chi2 += r.z * r.z;
      ++n;
    }
  res_.dof = std::max(1, n - int(free_.size()));
  res_.baseline_p = chi_square_p_value(chi2, res_.dof);
  for (const ObservableInfo& info : a_.observables()) {
    std::vector<const ResidualRow*> rows;
    for (const ResidualRow& r : res_.before)
      if (r.observable == info.name && std::isfinite(r.z)) rows.push_back(&r);
    if (rows.empty()) continue;
    Trend best;
    best.observable = info.name;
    for (const auto& [var, logv] : vars) {
      std::vector<double> v, z;
      for (const ResidualRow* r : rows) {
        const ComparedRecording* t = nullptr;
        for (const ComparedRecording& tt : recs())
          if (tt.id == r->recording) t = &tt;
        if (!t || !t->conditions.count(var)) break;
        const double x = t->conditions.at(var);
        v.push_back(logv ? std::log(std::max(x, 1e-300)) : x);
        z.push_back(r->z);
      }
      if (v.size() != rows.size() || v.size() < 3) continue;
      const double mv = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
      const double mz = std::accumulate(z.begin(), z.end(), 0.0) / z.size();
      double sxy = 0, sxx = 0, syy = 0;
      for (std::size_t i = 0; i < v.size(); ++i) {
        sxy += (v[i] - mv) * (z[i] - mz);
        sxx += (v[i] - mv) * (v[i] - mv);
        syy += (z[i] - mz) * (z[i] - mz);
      }
      if (sxx <= 1e-12 * (1 + mv * mv)) continue;  // this variable does not vary
      const double corr = syy > 0 ? sxy / std::sqrt(sxx * syy) : 0;
      if (best.variable.empty() || std::fabs(corr) > std::fabs(best.correlation)) {
        best.variable = var;
        best.correlation = corr;
        best.slope = sxy / sxx;
        best.log_variable = logv;
      }
    }
    if (!best.variable.empty()) res_.trends.push_back(best);
    double zmax = 0;
    const ResidualRow* worst = nullptr;
    for (const ResidualRow* r : rows)
      if (std::fabs(r->z) > zmax) {
        zmax = std::fabs(r->z);
        worst = r;
      }
    if (zmax <= 2 || !worst) continue;
    ++deviating;
    // the recordings at the lowest and highest value of the condition the residual follows (the
    // primary condition when no variable varies)
    auto value_of = [&](const ResidualRow* r) {
      if (best.variable.empty()) return r->condition;
      const auto& c = recs()[index_of(r->recording)].conditions;
      const auto f = c.find(best.variable);
      return f == c.end() ? r->condition : f->second;
    };
    const ResidualRow* lo = rows.front();
    const ResidualRow* hi = rows.front();
    for (const ResidualRow* r : rows) {
      if (value_of(r) < value_of(lo)) lo = r;
      if (value_of(r) > value_of(hi)) hi = r;
    }
    auto at = [&](const ResidualRow* r) {
      const bool logs = info.log_scale;
      const double rel = logs ? r->simulated / r->measured - 1 : r->simulated - r->measured;
      const bool degrees = info.name.size() > 4 && info.name.compare(info.name.size() - 4, 4, "_deg") == 0;
      std::string s = (logs ? pct(rel) : number_text(std::fabs(rel), 2) + (degrees ? " deg" : "")) +
                      (rel < 0 ? " below" : " above") +
                      " the measurement at " + a_.condition_text(index_of(r->recording)) + " (z = " + fixed(r->z, 1) + ")";
      return s;
    };
    sentence << "The simulated " << pretty(info.name) << " (" << info.part << ") is " << at(lo);
    if (hi != lo) sentence << " and " << at(hi);
    sentence << ".";
    if (!best.variable.empty() && std::fabs(best.correlation) >= 0.7 && rows.size() >= 3) {
      // z = meas - sim: z falling with the variable means the simulation's shortfall grows as it falls, ...
      const bool short_fall = lo->z > 0 || hi->z > 0;
      const std::string what = short_fall ? "shortfall" : "excess";
      const bool grows_as_rises = (best.slope > 0) == short_fall;
      std::string var = pretty(best.variable);
      sentence << " The " << what << " grows as the " << var << (grows_as_rises ? " rises" : " falls")
               << " (correlation of z with " << (best.log_variable ? "ln " : "") << var << " "
               << fixed(best.correlation, 2) << ").";
    }
    sentence << " ";
  }
  std::ostringstream head;
  head << "Baseline (" << (res_.material.empty() ? std::string("the base configuration") : res_.material) << ", ";
  for (std::size_t i = 0; i < free_.size(); ++i)
    head << (i ? ", " : "") << free_[i].name << " = " << number_text(res_.free_values[i], 3);
  head << " calibrated): chi-square " << fixed(chi2, 1) << " for " << n << " residuals (" << res_.dof
       << " degrees of freedom, p = " << number_text(res_.baseline_p, 2) << "). ";
  if (deviating == 0)
    head << "Every observable of every recording is within 2 noise units. ";
  res_.sentence = head.str() + sentence.str();
  while (!res_.sentence.empty() && res_.sentence.back() == ' ') res_.sentence.pop_back();
}

AnalysisResult Pipeline::run(AnalysisResult res) {
  const auto t0 = Clock::now();
  res_ = std::move(res);
  load();
  const std::size_t k = free_.size();
  const ParameterSpace fspace(free_);
  // ---- baseline design
  const calibration::Design design = k == 1 ? calibration::full_factorial(fspace, o_.baseline_levels)
                                            : calibration::latin_hypercube(fspace, int(2 * (1 + 2 * k + k * (k - 1) / 2)), 7);
  {
    std::vector<Run> batch;
    for (Eigen::Index r = 0; r < design.runs(); ++r)
      for (std::size_t j = 0; j < recs().size(); ++j)
        for (std::uint64_t s : design_seeds_) {
          Run run;
          run.j = j;
          run.x = design.points.row(r).transpose();
          run.seed = s;
          batch.push_back(run);
        }
    base_runs_ = execute(batch, "baseline design");
  }
  base_models_ = fit_models(base_runs_, fspace, {}, base_have_);
  Fit f0 = solve(base_models_, base_have_, 0, false);
  theta0_ = f0.point;
  say("baseline: " + [&] {
    std::string s;
    for (std::size_t i = 0; i < k; ++i) s += (i ? ", " : "") + free_[i].name + " = " + number_text(theta0_[Eigen::Index(i)], 4);
    return s;
  }());
  // ---- noise: the answer re-run at every seed
  resim_runs_ = rerun_at(theta0_, {}, "noise (baseline at other packing seeds)");
  for (const ObservableInfo& info : a_.observables()) {
    double pooled = 0;
    int dof = 0;
    for (std::size_t j = 0; j < recs().size(); ++j) {
      std::vector<double> v;
      for (std::size_t r : resim_runs_)
        if (runs_[r].ok && runs_[r].j == j && runs_[r].obs.count(info.name)) {
          const double y = compared(info, runs_[r].obs.at(info.name));
          if (std::isfinite(y)) v.push_back(y);
        }
      if (v.size() < 2) continue;
      const double m = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
      for (double y : v) pooled += (y - m) * (y - m);
      dof += int(v.size()) - 1;
    }
    if (dof > 0) scatter_[info.name] = std::sqrt(pooled / dof);
    res_.sim_scatter.push_back(dof > 0 ? scatter_[info.name] : kNaN);
  }
  for (Item& item : items_) {
    const double ss = scatter_.count(item.o->name) ? scatter_.at(item.o->name) : 0.0;
    item.sigma = std::sqrt(item.s_meas * item.s_meas + ss * ss * (1 + 1.0 / double(design_seeds_.size())));
  }
  f0 = solve(base_models_, base_have_, 0, false);
  r_fit_ = f0.z;
  anchor(base_models_, base_have_, runs_[resim_runs_.front()].x, mean_of(resim_runs_));
  f0 = solve(base_models_, base_have_, 0, false);
  res_.free_values.assign(f0.point.data(), f0.point.data() + f0.point.size());
  res_.free_lo.assign(f0.lo.data(), f0.lo.data() + f0.lo.size());
  res_.free_hi.assign(f0.hi.data(), f0.hi.data() + f0.hi.size());
  r0_ = f0.z;
  res_.baseline_chi2 = f0.chi2;
  res_.baseline_aic = f0.chi2 + 2.0 * double(k);
  res_.baseline_heldout_z = heldout(base_models_, base_have_);
  res_.baseline_heldout_rms = rms(res_.baseline_heldout_z);
  res_.baseline_heldout_chi2 = sum_sq(res_.baseline_heldout_z);
  theta0_ = f0.point;
  // the "before" table: the re-runs (at the provisional answer), all seeds
  res_.before = residual_rows(resim_runs_);
  for (std::size_t j = 0; j < recs().size(); ++j) {
    AnalysisResult::Curve c;
    for (std::size_t r : resim_runs_)
      if (runs_[r].j == j && runs_[r].seed == design_seeds_.front() && runs_[r].ok) c = runs_[r].curve;
    res_.before_curves.push_back(c);
  }
  locate();
  say("locate: " + res_.sentence);
  screen_and_select();
  res_.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  res_.ok = true;
  return res_;
}

void Pipeline::screen_and_select() {
  const std::size_t k = free_.size();
  const std::size_t m = items_.size();
  const CandidateContext ctx = a_.context();
  std::vector<std::string> names = o_.candidates;
  if (names.empty())
    for (const Candidate& c : candidate_library()) names.push_back(c.name);
  // baseline directions (noise units) and residuals at the answer
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(Eigen::Index(m), Eigen::Index(k));
  Eigen::VectorXd r = Eigen::VectorXd::Zero(Eigen::Index(m));
  for (std::size_t it = 0; it < m; ++it) {
    if (!base_have_[it] || !std::isfinite(r0_[it])) continue;
    J.row(Eigen::Index(it)) = base_models_[it].gradient(theta0_).transpose() / items_[it].sigma;
    r[Eigen::Index(it)] = r0_[it];
  }
  // scale J's columns by the free ranges so that the projection is well conditioned
  for (std::size_t i = 0; i < k; ++i) J.col(Eigen::Index(i)) *= (free_[i].hi - free_[i].lo);
  // Bound-aware screening (the angle of repose: one observable per recording, so a mechanism that
  // shifts every angle alike is parallel to the friction direction): a free parameter the
  // baseline drove to a bound of its range cannot move further, so its direction is not projected
  // out; what it could still do inward is left to the fit, which judges every candidate.
  std::vector<Eigen::Index> keep;
  for (std::size_t i = 0; i < k; ++i) {
    const double span = free_[i].hi - free_[i].lo, x = theta0_[Eigen::Index(i)];
    const bool at_bound = x <= free_[i].lo + 1e-3 * span || x >= free_[i].hi - 1e-3 * span;
    if (!(a_.bound_aware_screening() && at_bound)) keep.push_back(Eigen::Index(i));
    else res_.notes.push_back("screening: " + free_[i].name + " is at a bound of its range (" + number_text(x, 4) +
                              "); its direction is not projected out of the signatures");
  }
  Eigen::MatrixXd Jk(J.rows(), Eigen::Index(keep.size()));
  for (std::size_t i = 0; i < keep.size(); ++i) Jk.col(Eigen::Index(i)) = J.col(keep[i]);
  auto project = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    if (Jk.cols() == 0) return v;
    return v - Jk * Jk.colPivHouseholderQr().solve(v);
  };
  const Eigen::VectorXd rp = project(r);
  // The interval a candidate's strength is fitted over follows from the amplitude its signature
  // needs against the residuals of the surrogate before it was anchored: the fit is made with
  // surrogates of the same runs, so that is how far they must reach. (The residuals the re-runs
  // measure, larger where the surrogate flattered itself, judge the gain.)
  Eigen::VectorXd r_unanchored = Eigen::VectorXd::Zero(Eigen::Index(m));
  for (std::size_t it = 0; it < m && it < r_fit_.size(); ++it)
    if (base_have_[it] && std::isfinite(r_fit_[it])) r_unanchored[Eigen::Index(it)] = r_fit_[it];
  const Eigen::VectorXd rup = project(r_unanchored);
  const bool beyond_noise = res_.baseline_p < o_.alpha;
  // ---- screening runs: every available candidate at its screening value, design seeds
  struct Screen { const Candidate* c; double off, value; CandidateRange range; std::vector<std::size_t> runs; };
  std::vector<Screen> screens;
  std::vector<Run> batch;
  for (const std::string& nm : names) {
    const Candidate* c = find_candidate(nm);
    CandidateOutcome out;
    out.name = nm;
    const std::string why = a_.unavailable(*c);
    if (!why.empty()) {
      out.status = "unavailable";
      out.why = why;
      res_.candidates.push_back(out);
      continue;
    }
    Screen s{c, a_.off_value(*c), 0, a_.range(*c, ctx), {}};
    s.value = c->discrete ? 1.0 : s.off + c->screening_fraction * (s.range.hi - s.off);
    screens.push_back(s);
  }
  // The amplitude a (1 = the screening value) of a signature sp that best explains a residual rv
  // (both with the directions already accounted for projected out), inside the candidate's range,
  // and the chi-square it removes (linear): gain = 2 a rv.sp - a^2 sp.sp.
  auto best_amplitude = [](const Screen& s, const Eigen::VectorXd& sp, const Eigen::VectorXd& rv, double& gain) {
    const double ss = sp.squaredNorm(), rs = rv.dot(sp);
    double a = 1;
    if (!s.c->discrete) {
      a = ss > 0 ? rs / ss : 0;
      if (s.c->one_sided) a = std::max(0.0, a);
      const double amax = (s.range.hi - s.off) / (s.value - s.off);
      const double amin = s.c->one_sided ? 0.0 : (s.range.lo - s.off) / (s.value - s.off);
      a = std::clamp(a, std::min(amin, amax), std::max(amin, amax));
    }
    gain = 2 * a * rs - a * a * ss;
    return a;
  };
  std::vector<std::size_t> screen_first;
  for (const Screen& s : screens) {
    screen_first.push_back(batch.size());
    for (std::size_t j = 0; j < recs().size(); ++j)
      for (std::uint64_t seed : design_seeds_) {
        Run run;
        run.j = j;
        run.x = theta0_;  // the provisional answer: the same point as the re-runs (common seeds)
        run.x = runs_[resim_runs_.front()].x;
        run.on = {{s.c, s.value}};
        run.seed = seed;
        batch.push_back(run);
      }
  }
  const std::vector<std::size_t> sidx = execute(batch, "screening (" + std::to_string(screens.size()) + " candidates)");
  for (std::size_t a = 0; a < screens.size(); ++a)
    for (std::size_t b = 0; b < recs().size() * design_seeds_.size(); ++b) screens[a].runs.push_back(sidx[screen_first[a] + b]);
  // A signature: per residual item, the mean over the design seeds of (a run with the mechanism
  // minus the run without it at the same recording and packing seed) / sigma.
  auto signature_of = [&](const std::vector<std::size_t>& with, const std::vector<std::size_t>& without) {
    Eigen::VectorXd sig = Eigen::VectorXd::Zero(Eigen::Index(m));
    for (std::size_t it = 0; it < m; ++it) {
      double d = 0;
      int n = 0;
      for (std::uint64_t seed : design_seeds_) {
        const Run* on = nullptr;
        const Run* off = nullptr;
        for (std::size_t rr : with)
          if (runs_[rr].j == items_[it].j && runs_[rr].seed == seed) on = &runs_[rr];
        for (std::size_t rr : without)
          if (runs_[rr].j == items_[it].j && runs_[rr].seed == seed) off = &runs_[rr];
        if (!on || !off || !on->ok || !off->ok) continue;
        const auto a = on->obs.find(items_[it].o->name), b = off->obs.find(items_[it].o->name);
        if (a == on->obs.end() || b == off->obs.end()) continue;
        const double ya = compared(*items_[it].o, a->second), yb = compared(*items_[it].o, b->second);
        if (!std::isfinite(ya) || !std::isfinite(yb)) continue;
        d += ya - yb;
        ++n;
      }
      if (n) sig[Eigen::Index(it)] = d / n / items_[it].sigma;
    }
    return sig;
  };
  std::vector<CandidateOutcome> screened;
  for (const Screen& s : screens) {
    CandidateOutcome out;
    out.name = s.c->name;
    out.status = "screened";
    out.off_value = s.off;
    out.screening_value = s.value;
    const Eigen::VectorXd sig = signature_of(s.runs, resim_runs_);
    out.signature.assign(sig.data(), sig.data() + sig.size());
    const Eigen::VectorXd sp = project(sig);
    const double ss = sp.squaredNorm(), rs = rp.dot(sp);
    out.screening_cosine = ss > 0 && rp.norm() > 0 ? rs / std::sqrt(ss) / rp.norm() : 0;
    best_amplitude(s, sp, rp, out.screening_gain);  // the gain: against the residuals measured
    double unused = 0;
    out.screening_amplitude = best_amplitude(s, sp, rup, unused);  // the fit's interval
    screened.push_back(out);
  }
  std::sort(screened.begin(), screened.end(),
            [](const CandidateOutcome& a, const CandidateOutcome& b) { return a.screening_gain > b.screening_gain; });
  // ---- selection: fit the likely few
  std::vector<std::size_t> to_fit;
  for (std::size_t i = 0; i < screened.size(); ++i) {
    if (!beyond_noise) {
      screened[i].why = "not fitted: the baseline is within noise";
      continue;
    }
    if (int(to_fit.size()) >= o_.max_fits) {
      screened[i].why = "not fitted: screening gain " + fixed(screened[i].screening_gain, 1) + " below the " +
                        std::to_string(o_.max_fits) + " fitted";
      continue;
    }
    if (screened[i].screening_gain < o_.min_aic_gain) {
      screened[i].why = "not fitted: its signature removes only " + fixed(screened[i].screening_gain, 1) +
                        " of the chi-square (cosine with the residual pattern " + fixed(screened[i].screening_cosine, 2) + ")";
      continue;
    }
    to_fit.push_back(i);
  }
  // the interval each fitted candidate's strength was fitted over and the runs its fit used (a
  // pair's design and response surfaces start from them)
  struct Interval { const Candidate* c = nullptr; double off = 0, p_far = 0, p_lo = 0, p_hi = 0; std::vector<std::size_t> use; };
  std::map<std::string, Interval> intervals;
  std::map<std::string, std::vector<double>> fit_z;  // each fitted candidate's residuals at its fit (noise units)
  // each fitted candidate's re-runs at its fitted point, every recording and packing seed: they
  // anchor its surrogate there (anchor()) and, for the winner, give the before / after table
  std::map<std::string, std::vector<std::size_t>> resim_at;
  // The fitted interval of p from an amplitude (x 2 for curvature), inside the range: [off, far].
  auto far_end = [](const Screen& s, double amplitude, double& p_lo, double& p_hi) {
    const double side = amplitude >= 0 ? s.range.hi - s.off : s.range.lo - s.off;
    double delta = 2 * amplitude * (s.value - s.off);
    const double mag = std::clamp(std::fabs(delta), 0.15 * std::fabs(side), std::fabs(side));
    delta = side >= 0 ? mag : -mag;
    const double p_far = s.off + delta;
    p_lo = std::min(s.off, p_far);
    p_hi = std::max(s.off, p_far);
    return p_far;
  };
  const calibration::Design free_pts = k == 1 ? calibration::full_factorial(ParameterSpace(free_), 3)
                                              : calibration::latin_hypercube(ParameterSpace(free_), int(2 * k + 2), 11);
  // A fit's outcome: the refitted free parameters, the strengths (the fitted point's `dims`
  // coordinates after the free ones: none for a switch, which reads 1; a pair's two also in
  // `strengths`), the chi-square, AIC with `added` parameters over the baseline's, held-out scores.
  auto record_fit = [&](CandidateOutcome& out, const Fit& f, const std::vector<ResponseModel>& models,
                        const std::vector<bool>& have, std::size_t dims, std::size_t added) {
    out.fitted = true;
    out.status = "fitted";
    out.free_values.assign(f.point.data(), f.point.data() + Eigen::Index(k));
    if (dims > 1) out.strengths.assign(f.point.data() + Eigen::Index(k), f.point.data() + Eigen::Index(k + dims));
    out.strength = dims ? f.point[Eigen::Index(k)] : 1.0;
    out.strength_lo = dims ? f.lo[Eigen::Index(k)] : 1.0;
    out.strength_hi = dims ? f.hi[Eigen::Index(k)] : 1.0;
    out.chi2 = f.chi2;
    out.aic = f.chi2 + 2.0 * double(k + added);
    out.heldout_z = heldout(models, have);
    out.heldout_rms = rms(out.heldout_z);
    out.heldout_chi2 = sum_sq(out.heldout_z);
  };
  for (std::size_t i : to_fit) {
    CandidateOutcome& out = screened[i];
    const Candidate* c = find_candidate(out.name);
    const Screen* s = nullptr;
    for (const Screen& sc : screens)
      if (sc.c == c) s = &sc;
    double p_far = 1, p_lo = 0, p_hi = 1;
    if (!c->discrete) p_far = far_end(*s, out.screening_amplitude, p_lo, p_hi);
    std::vector<Run> fb;
    const std::vector<double> levels = c->discrete ? std::vector<double>{1.0}
                                                   : std::vector<double>{s->off + 0.5 * (p_far - s->off), p_far};
    const calibration::Design& where = c->discrete ? calibration::full_factorial(ParameterSpace(free_), o_.baseline_levels) : free_pts;
    for (Eigen::Index r0 = 0; r0 < where.runs(); ++r0)
      for (double p : levels)
        for (std::size_t j = 0; j < recs().size(); ++j)
          for (std::uint64_t seed : design_seeds_) {
            Run run;
            run.j = j;
            run.x = where.points.row(r0).transpose();
            run.on = {{c, p}};
            run.seed = seed;
            fb.push_back(run);
          }
    const std::vector<std::size_t> fidx = execute(fb, "fit " + c->name);
    out.runs = fidx.size() + s->runs.size();
    std::vector<std::size_t> use = fidx;
    std::vector<ParameterRange> ranges = free_;
    std::vector<Mechanism> dims;
    if (!c->discrete) {
      for (std::size_t rr : base_runs_) use.push_back(rr);
      for (std::size_t rr : resim_runs_)
        if (std::find(design_seeds_.begin(), design_seeds_.end(), runs_[rr].seed) != design_seeds_.end()) use.push_back(rr);
      if (s->value >= p_lo && s->value <= p_hi)
        for (std::size_t rr : s->runs) use.push_back(rr);
      ranges.push_back({c->name, p_lo, p_hi});
      dims.push_back({c, s->off});
    } else {
      for (std::size_t rr : s->runs) use.push_back(rr);
    }
    const ParameterSpace space(ranges);
    std::vector<bool> have;
    std::vector<ResponseModel> models = fit_models(use, space, dims, have);
    Fit f;
    try {
      f = solve(models, have, 0, false);
    } catch (const std::exception& e) {
      out.why = std::string("fit failed: ") + e.what();
      continue;
    }
    const std::vector<Mechanism> on = c->discrete ? std::vector<Mechanism>{{c, 1.0}}
                                                  : std::vector<Mechanism>{{c, f.point[Eigen::Index(k)]}};
    const std::vector<std::size_t> at = rerun_at(f.point, on, "fit " + c->name + " re-simulated");
    anchor(models, have, f.point, mean_of(at));
    f = evaluate(models, have, f);
    resim_at[c->name] = at;
    out.runs += at.size();
    record_fit(out, f, models, have, c->discrete ? 0 : 1, 1);
    if (!c->discrete) intervals[c->name] = Interval{c, s->off, p_far, p_lo, p_hi, use};
    fit_z[c->name] = f.z;
    say("fit " + c->name + ": " + c->describe(out.strength) + ", chi-square " + fixed(out.chi2, 1) + ", AIC " +
        fixed(out.aic, 1) + " (baseline " + fixed(res_.baseline_aic, 1) + "), held-out rms z " + fixed(out.heldout_rms, 2) +
        " (baseline " + fixed(res_.baseline_heldout_rms, 2) + ")");
  }
  // ---- a pair, where the evidence calls for it: the best single candidate gains on its own but
  // still leaves the recordings beyond noise, and another candidate's signature explains what it
  // leaves (its residuals, with the free parameters' and its own directions projected out)
  int residual_items = 0;
  for (double z : r0_) residual_items += std::isfinite(z) ? 1 : 0;
  int first = -1;  // the best single candidate by AIC among the continuous ones that gain
  for (std::size_t i = 0; i < screened.size(); ++i)
    if (screened[i].fitted && intervals.count(screened[i].name) && res_.baseline_aic - screened[i].aic >= o_.min_aic_gain &&
        (first < 0 || screened[i].aic < screened[std::size_t(first)].aic))
      first = int(i);
  if (o_.fit_pairs && beyond_noise && first >= 0) {
    const CandidateOutcome b1 = screened[std::size_t(first)];
    // Beyond noise as the conclusion judges the winner: its re-runs at its answer against the
    // recordings (the anchored surrogate's chi-square can read lower than the runs' own)
    RerunChi2 one = rerun_chi2(residual_rows(resim_at.at(b1.name)), 1);
    if (one.n == 0)  // every re-run failed: the fit's own chi-square
      one = {b1.chi2, chi2_p(b1.chi2, residual_items, 1), residual_items};
    const double chi_one = one.chi2, p_one = one.p;
    const Interval I1 = intervals.at(b1.name);
    // the partner: the signature that best explains b1's residuals
    Eigen::MatrixXd Jb(Jk.rows(), Jk.cols() + 1);
    Eigen::VectorXd s1 = Eigen::VectorXd::Map(b1.signature.data(), Eigen::Index(b1.signature.size()));
    Jb << Jk, s1;
    Eigen::VectorXd r1 = Eigen::VectorXd::Zero(Eigen::Index(m));
    const std::vector<double>& z1 = fit_z.at(b1.name);
    for (std::size_t it = 0; it < m && it < z1.size(); ++it)
      if (std::isfinite(z1[it])) r1[Eigen::Index(it)] = z1[it];
    auto project1 = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd { return v - Jb * Jb.colPivHouseholderQr().solve(v); };
    const Eigen::VectorXd r1p = project1(r1);
    // The partners' signatures are taken again at b1's answer, b1 on (its design-seed re-runs are
    // the runs without the partner): there the free parameters, and so a mechanism's effect, can
    // differ from the baseline's answer, where they may sit at a bound. Only where b1 leaves the
    // recordings beyond noise: (C - 1) M S_d runs.
    std::map<const Candidate*, Eigen::VectorXd> sig_at_b1;
    const std::vector<std::size_t>& b1_runs = resim_at.at(b1.name);
    if (p_one < o_.alpha) {
      std::vector<Run> rb;
      std::vector<std::pair<const Candidate*, std::size_t>> first_of;
      for (const Screen& sc : screens) {
        if (sc.c == I1.c || sc.c->discrete) continue;
        first_of.emplace_back(sc.c, rb.size());
        for (std::size_t j = 0; j < recs().size(); ++j)
          for (std::uint64_t seed : design_seeds_)
            for (std::size_t rr : b1_runs)
              if (runs_[rr].j == j && runs_[rr].seed == seed) {
                Run run;
                run.j = j;
                run.x = runs_[rr].x;
                run.on = runs_[rr].on;
                run.on.push_back({sc.c, sc.value});
                run.seed = seed;
                rb.push_back(run);
                break;
              }
      }
      if (!rb.empty()) {
        const std::vector<std::size_t> ridx =
            execute(rb, "pair partners at " + b1.name + "'s answer (" + std::to_string(first_of.size()) + " candidates)");
        for (std::size_t q = 0; q < first_of.size(); ++q) {
          const std::size_t end = q + 1 < first_of.size() ? first_of[q + 1].second : ridx.size();
          const std::vector<std::size_t> with(ridx.begin() + long(first_of[q].second), ridx.begin() + long(end));
          sig_at_b1[first_of[q].first] = signature_of(with, b1_runs);
        }
      }
    }
    const Screen* partner = nullptr;
    double partner_gain = 0, partner_a = 0;
    for (const Screen& sc : screens) {
      if (sc.c == I1.c || sc.c->discrete) continue;
      Eigen::VectorXd sig;
      if (sig_at_b1.count(sc.c)) {
        sig = sig_at_b1.at(sc.c);
      } else {
        const CandidateOutcome* so = nullptr;
        for (const CandidateOutcome& c : screened)
          if (c.name == sc.c->name && c.members.empty()) so = &c;
        if (!so || so->signature.size() != m) continue;
        sig = Eigen::VectorXd::Map(so->signature.data(), Eigen::Index(m));
      }
      double g = 0;
      const double a = best_amplitude(sc, project1(sig), r1p, g);
      if (!partner || g > partner_gain) {
        partner = &sc;
        partner_gain = g;
        partner_a = a;
      }
    }
    if (p_one >= o_.alpha) {
      res_.notes.push_back("pairs: not fitted: " + b1.name + " alone brings the recordings within noise (chi-square " +
                           fixed(chi_one, 1) + " re-run at its answer, p = " + number_text(p_one, 2) + ")");
    } else if (!partner || partner_gain < o_.min_aic_gain) {
      res_.notes.push_back("pairs: not fitted: " + b1.name + " leaves the recordings beyond noise (p = " + number_text(p_one, 2) +
                           "), but no other candidate's signature explains what it leaves" +
                           (partner ? " (the best, " + partner->c->name + ", removes " + fixed(partner_gain, 1) + ")" : std::string()));
    } else {
      Interval I2;
      if (intervals.count(partner->c->name)) {
        I2 = intervals.at(partner->c->name);
      } else {
        I2.c = partner->c;
        I2.off = partner->off;
        I2.p_far = far_end(*partner, partner_a, I2.p_lo, I2.p_hi);
        if (partner->value >= I2.p_lo && partner->value <= I2.p_hi) I2.use = partner->runs;
      }
      const std::string pname = b1.name + "+" + I2.c->name;
      say("pair: " + b1.name + " leaves chi-square " + fixed(chi_one, 1) + " re-run at its answer (p = " + number_text(p_one, 2) + "); " +
          I2.c->name + "'s signature explains " + fixed(partner_gain, 1) + " of it");
      std::vector<Run> pb;
      for (Eigen::Index r0 = 0; r0 < free_pts.runs(); ++r0)
        for (double f1 : {0.5, 1.0})
          for (double f2 : {0.5, 1.0})
            for (std::size_t j = 0; j < recs().size(); ++j)
              for (std::uint64_t seed : design_seeds_) {
                Run run;
                run.j = j;
                run.x = free_pts.points.row(r0).transpose();
                run.on = {{I1.c, I1.off + f1 * (I1.p_far - I1.off)}, {I2.c, I2.off + f2 * (I2.p_far - I2.off)}};
                run.seed = seed;
                pb.push_back(run);
              }
      const std::vector<std::size_t> pidx = execute(pb, "fit the pair " + pname);
      std::set<std::size_t> uses(pidx.begin(), pidx.end());
      uses.insert(I1.use.begin(), I1.use.end());
      uses.insert(I2.use.begin(), I2.use.end());
      std::vector<ParameterRange> ranges = free_;
      ranges.push_back({I1.c->name, I1.p_lo, I1.p_hi});
      ranges.push_back({I2.c->name, I2.p_lo, I2.p_hi});
      std::vector<bool> have;
      const std::vector<Mechanism> pair_dims{{I1.c, I1.off}, {I2.c, I2.off}};
      std::vector<ResponseModel> models =
          fit_models(std::vector<std::size_t>(uses.begin(), uses.end()), ParameterSpace(ranges), pair_dims, have);
      CandidateOutcome out;
      out.name = pname;
      out.members = {I1.c->name, I2.c->name};
      out.status = "screened";
      out.screening_gain = partner_gain;
      out.screening_cosine = out.screening_amplitude = kNaN;
      out.runs = pidx.size();
      try {
        Fit f = solve(models, have, 0, false);
        const std::vector<std::size_t> at =
            rerun_at(f.point, {{I1.c, f.point[Eigen::Index(k)]}, {I2.c, f.point[Eigen::Index(k + 1)]}},
                     "fit the pair " + pname + " re-simulated");
        anchor(models, have, f.point, mean_of(at));
        f = evaluate(models, have, f);
        resim_at[pname] = at;
        out.runs += at.size();
        record_fit(out, f, models, have, 2, 2);
        say("fit the pair " + pname + ": " + I1.c->describe(out.strengths[0]) + " and " + I2.c->describe(out.strengths[1]) +
            ", chi-square " + fixed(out.chi2, 1) + ", AIC " + fixed(out.aic, 1) + " (" + b1.name + " alone " + fixed(b1.aic, 1) +
            "), held-out rms z " + fixed(out.heldout_rms, 2));
      } catch (const std::exception& e) {
        out.why = std::string("fit failed: ") + e.what();
      }
      screened.push_back(out);
    }
  }
  // ---- the verdict: the best single candidate, then a pair only if it beats that one
  auto gains = [&](const CandidateOutcome& c, double aic, double heldout_chi2) {
    return aic - c.aic >= o_.min_aic_gain && c.heldout_chi2 < heldout_chi2;
  };
  int best = -1;
  for (std::size_t i = 0; i < screened.size(); ++i) {
    const CandidateOutcome& c = screened[i];
    if (!c.fitted || !c.members.empty() || !gains(c, res_.baseline_aic, res_.baseline_heldout_chi2)) continue;
    if (best < 0 || c.heldout_chi2 < screened[std::size_t(best)].heldout_chi2) best = int(i);
  }
  const int best_single = best;
  for (std::size_t i = 0; i < screened.size(); ++i) {
    const CandidateOutcome& c = screened[i];
    if (!c.fitted || c.members.empty()) continue;
    const double ref_aic = best_single >= 0 ? screened[std::size_t(best_single)].aic : res_.baseline_aic;
    const double ref_held = best_single >= 0 ? screened[std::size_t(best_single)].heldout_chi2 : res_.baseline_heldout_chi2;
    if (gains(c, ref_aic, ref_held)) best = int(i);
  }
  for (std::size_t i = 0; i < screened.size(); ++i) {
    CandidateOutcome& c = screened[i];
    if (!c.fitted || int(i) == best) continue;
    const bool pair_vs_single = !c.members.empty() && best_single >= 0;
    const std::string ref = pair_vs_single ? screened[std::size_t(best_single)].name + " alone" : "the baseline";
    const double ref_aic = pair_vs_single ? screened[std::size_t(best_single)].aic : res_.baseline_aic;
    const double ref_held = pair_vs_single ? screened[std::size_t(best_single)].heldout_chi2 : res_.baseline_heldout_chi2;
    const double gain = ref_aic - c.aic;
    if (gain < o_.min_aic_gain)
      c.why = "AIC gain " + fixed(gain, 1) + " over " + ref + " is below " + fixed(o_.min_aic_gain, 1);
    else if (!(c.heldout_chi2 < ref_held))
      c.why = "does not predict held-out conditions better than " + ref + " (held-out chi-square " + fixed(c.heldout_chi2, 1) +
              " vs " + fixed(ref_held, 1) + ")";
    else
      c.why = "held-out chi-square " + fixed(c.heldout_chi2, 1) + " vs the winner's " +
              fixed(screened[std::size_t(best)].heldout_chi2, 1);
  }
  if (!beyond_noise) {
    res_.verdict = "nothing_missing";
    res_.conclusion = "Nothing is missing: the baseline reproduces every recording within the combined noise (chi-square " +
                      fixed(res_.baseline_chi2 > 0 ? sum_sq([&] { std::vector<double> z; for (auto& r : res_.before) z.push_back(r.z); return z; }()) : 0, 1) +
                      ", p = " + number_text(res_.baseline_p, 2) + " >= " + number_text(o_.alpha, 2) + ").";
  } else if (best < 0) {
    res_.verdict = "unexplained";
    res_.conclusion = "The baseline deviates beyond noise (p = " + number_text(res_.baseline_p, 2) +
                      "), but no candidate of the library explains it: none gains " + fixed(o_.min_aic_gain, 1) +
                      " in AIC and predicts held-out conditions better.";
  }
  // ranking: winner, fitted by held-out chi-square, screened by gain, unavailable
  std::vector<CandidateOutcome> ranked;
  if (best >= 0) {
    screened[std::size_t(best)].status = "winner";
    ranked.push_back(screened[std::size_t(best)]);
  }
  std::vector<CandidateOutcome> fitted, rest;
  for (std::size_t i = 0; i < screened.size(); ++i) {
    if (int(i) == best) continue;
    (screened[i].fitted ? fitted : rest).push_back(screened[i]);
  }
  std::sort(fitted.begin(), fitted.end(),
            [](const CandidateOutcome& a, const CandidateOutcome& b) { return a.heldout_chi2 < b.heldout_chi2; });
  for (auto& c : fitted) ranked.push_back(c);
  for (auto& c : rest) ranked.push_back(c);
  for (auto& c : res_.candidates) ranked.push_back(c);  // the unavailable ones
  res_.candidates = ranked;
  // ---- the winner at every recording, every seed
  std::vector<std::size_t> after_runs;
  if (best >= 0) {
    const CandidateOutcome& w = res_.candidates.front();
    std::vector<Mechanism> on;
    if (w.members.empty()) on = {{find_candidate(w.name), w.strength}};
    else on = {{find_candidate(w.members[0]), w.strengths[0]}, {find_candidate(w.members[1]), w.strengths[1]}};
    res_.winner = w.name;
    res_.verdict = w.name;
    res_.strength = w.strength;
    for (const Mechanism& mm : on) {
      res_.winner_members.push_back(mm.cand->name);
      res_.winner_strengths.push_back(mm.p);
    }
    res_.winner_free_values = w.free_values;
    after_runs = resim_at.at(w.name);  // its re-runs at its fitted point, made when it was fitted
    res_.after = residual_rows(after_runs);
    std::vector<std::pair<std::string, double>> fv_named;
    for (std::size_t i = 0; i < k; ++i) fv_named.emplace_back(free_[i].name, w.free_values[i]);
    a_.record_winner(res_, fv_named, on);
    for (std::size_t j = 0; j < recs().size(); ++j) {
      AnalysisResult::Curve cv;
      for (std::size_t rr : after_runs)
        if (runs_[rr].j == j && runs_[rr].seed == design_seeds_.front() && runs_[rr].ok) cv = runs_[rr].curve;
      res_.after_curves.push_back(cv);
    }
    const RerunChi2 after = rerun_chi2(res_.after, int(on.size()));
    res_.after_chi2 = after.chi2;
    res_.after_heldout_rms = w.heldout_rms;
    std::string fv;
    for (std::size_t i = 0; i < k; ++i) fv += ", " + free_[i].name + " " + number_text(w.free_values[i], 3);
    std::string second;
    if (res_.candidates.size() > 1 && res_.candidates[1].fitted)
      second = "; next " + res_.candidates[1].name + " (held-out chi-square " + fixed(res_.candidates[1].heldout_chi2, 1) + ")";
    std::string physics, described;
    for (std::size_t q = 0; q < on.size(); ++q) {
      physics += (q ? " and " : "") + on[q].cand->physics;
      described += (q ? " and " : "") + on[q].cand->describe(on[q].p);
    }
    res_.conclusion = "Missing: " + physics + ". With " + described + fv + " the held-out rms residual falls from " +
                      fixed(res_.baseline_heldout_rms, 2) + " to " + fixed(w.heldout_rms, 2) + " noise units (x " +
                      fixed(res_.baseline_heldout_rms / std::max(w.heldout_rms, 1e-9), 1) + "), AIC by " +
                      fixed(res_.baseline_aic - w.aic, 1) + second + ".";
    // Re-run at its answer, does the winner bring the recordings within noise? If not, it explains
    // a part of the mismatch, and the reader must know that the rest is still unexplained.
    const int n_after = after.n;
    const double p_after = after.p;
    if (n_after > 0 && p_after < o_.alpha)
      res_.conclusion += " Re-run at that answer the recordings stay beyond noise (chi-square " +
                         fixed(res_.after_chi2, 1) + " for " + std::to_string(n_after) + " residuals, p = " +
                         number_text(p_after, 2) + "): it explains a part of the mismatch, not all of it.";
  }
  say("verdict: " + res_.conclusion);
}

}  // namespace

AnalysisResult run_analysis(const AnalysisOptions& o, ProtocolAdapter& a, AnalysisResult res) {
  Pipeline p(o, a);
  return p.run(std::move(res));
}

AnalysisResult analyse_triaxial(const AnalysisOptions& options) {
  options.validate();
  AnalysisResult res;
  TriaxialAdapter a(options, res);
  return run_analysis(options, a, std::move(res));
}

AnalysisResult analyse_angle_of_repose(const AnalysisOptions& options) {
  options.validate_aor();
  AnalysisResult res;
  std::unique_ptr<ProtocolAdapter> a = make_aor_adapter(options, res);
  return run_analysis(options, *a, std::move(res));
}

}  // namespace regolith::discrepancy

// Section V: "it suggests the existence of a linear function of k, r and e
// that actually defines the exploration time or that at least upperbounds it
// more tightly". The tightest such bound on the trees checked, with Z3's
// optimizer (see linear_bound.hpp).
//
// Encoding: a, b, c are real constants. Each distinct (e, r) checked gives one
// constraint a e/k + b r + c >= the largest worst t_c among its trees (the
// other trees of that (e, r) are implied); the necessary conditions of
// fit_linear_bound are six more linear constraints. The objectives:
//  - least total slack: minimize the sum over every tree of
//    (a e/k + b r + c - t), as a (sum e)/k + b (sum r) + c N - sum t, then
//    (among the optima) a, b and c lexicographically, so that the answer is
//    one bound;
//  - lexicographic: minimize a, then b, then c (nuZ's lexicographic priority,
//    three objectives in that order).
// The optimizer's answer: sat with finite optima gives the bound (read from
// its model as exact rationals); an objective at -oo means unbounded; unsat
// means no bound fits; unknown means Z3 gave up. A sat answer is then
// certified by the solver: the constraints and "the objective is smaller"
// (least slack), or "lexicographically smaller" (a < a* or a = a* and b < b*
// or a = a*, b = b* and c < c*), must be unsat. Only then is the bound called
// optimal (verdict proved).
#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <utility>

#include "mrdfs/proofs/linear_bound.hpp"

namespace mrdfs::proofs {

namespace {

z3::expr real_of(z3::context& ctx, const Fraction& x) {
  return ctx.real_val(fmt::format("{}/{}", x.numerator(), x.denominator()).c_str());
}

// Returns the value of a numeral expression, or nullopt (an infinite or
// infinitesimal value of the optimizer, or a number past 64 bits).
std::optional<Fraction> fraction_of(const z3::expr& e) {
  if (!e.is_numeral()) return std::nullopt;
  std::int64_t p = 0, q = 0;
  if (!e.numerator().is_numeral_i64(p) || !e.denominator().is_numeral_i64(q) || q == 0) return std::nullopt;
  return Fraction(p, q);
}

// The constraints shared by both objectives: one per distinct (e, r), and the
// necessary conditions.
struct Program {
  z3::context& ctx;
  z3::expr a, b, c;
  std::vector<z3::expr> constraints;
  z3::expr bound(std::uint64_t e, std::uint64_t r, std::uint64_t k) const {
    return a * real_of(ctx, Fraction(static_cast<std::int64_t>(e), static_cast<std::int64_t>(k))) +
           b * real_of(ctx, Fraction(static_cast<std::int64_t>(r))) + c;
  }
};

Program program(z3::context& ctx, std::span<const WorstCase> worst, std::uint64_t k, bool necessary) {
  Program p{ctx, ctx.real_const("a"), ctx.real_const("b"), ctx.real_const("c"), {}};
  std::map<std::pair<std::uint64_t, std::uint64_t>, std::uint64_t> largest;
  for (const WorstCase& w : worst) {
    std::uint64_t& t = largest[{w.edges, w.radius}];
    t = std::max(t, w.time);
  }
  for (const auto& [er, t] : largest)
    p.constraints.push_back(p.bound(er.first, er.second, k) >= real_of(ctx, Fraction(static_cast<std::int64_t>(t))));
  if (necessary) {
    const z3::expr two = ctx.real_val(2), zero = ctx.real_val(0);
    const z3::expr kk = real_of(ctx, Fraction(static_cast<std::int64_t>(k)));
    p.constraints.push_back((p.a - two) / kk >= zero);
    p.constraints.push_back((p.a - two) / kk + p.b >= zero);
    p.constraints.push_back((p.a - two) / kk + p.b + p.c >= zero);
    p.constraints.push_back(p.a / kk >= zero);
    p.constraints.push_back(p.a / kk + p.b >= two);
    p.constraints.push_back(p.a / kk + p.b + p.c >= two);
  }
  return p;
}

// The total slack as an expression, and its value for a given bound.
z3::expr slack_expression(const Program& p, std::span<const WorstCase> worst, std::uint64_t k) {
  std::int64_t edges = 0, radii = 0, times = 0;
  for (const WorstCase& w : worst) {
    edges += static_cast<std::int64_t>(w.edges);
    radii += static_cast<std::int64_t>(w.radius);
    times += static_cast<std::int64_t>(w.time);
  }
  return p.a * real_of(p.ctx, Fraction(edges, static_cast<std::int64_t>(k))) + p.b * real_of(p.ctx, Fraction(radii)) +
         p.c * real_of(p.ctx, Fraction(static_cast<std::int64_t>(worst.size()))) - real_of(p.ctx, Fraction(times));
}

std::string answer_text(z3::check_result r) {
  return r == z3::sat ? "sat" : r == z3::unsat ? "unsat" : "unknown";
}

LinearFit fit(std::span<const WorstCase> worst, std::uint64_t k, Objective objective, unsigned timeout_ms) {
  LinearFit out;
  out.objective = objective;
  Stopwatch watch;
  z3::context ctx;
  Program p = program(ctx, worst, k, true);
  z3::optimize opt(ctx);
  z3::params params = timeout_params(ctx, timeout_ms);
  params.set("priority", ctx.str_symbol("lex"));
  opt.set(params);
  for (const z3::expr& e : p.constraints) opt.add(e);
  const z3::expr slack = slack_expression(p, worst, k);
  std::vector<z3::optimize::handle> handles;
  // Least slack: ties between optima are broken lexicographically, so the
  // answer is one bound, not whichever vertex of the optimal face Z3 met.
  if (objective == Objective::least_slack) handles.push_back(opt.minimize(slack));
  for (const z3::expr& x : {p.a, p.b, p.c}) handles.push_back(opt.minimize(x));
  const z3::check_result answer = opt.check();
  std::string reason;
  if (answer == z3::unknown) reason = Z3_optimize_get_reason_unknown(ctx, opt);
  out.certificate = fmt::format("optimizer (nuZ, {} constraints over {} trees): {}", p.constraints.size(),
                                worst.size(), answer_text(answer));
  if (answer != z3::sat) {
    out.verdict = answer == z3::unsat ? Verdict::counterexample : verdict_of(answer, reason);
    out.certificate += answer == z3::unsat ? " (no linear bound fits the worst cases)" : " (" + reason + ")";
    out.seconds = watch.seconds();
    return out;
  }
  for (std::size_t h = 0; h < handles.size(); ++h) {
    if (!fraction_of(opt.lower(handles[h]))) {
      std::ostringstream value;
      value << opt.lower(handles[h]);
      out.verdict = Verdict::unknown;
      out.certificate += fmt::format("; objective {} is not finite ({})", h + 1, value.str());
      out.seconds = watch.seconds();
      return out;
    }
  }
  const z3::model m = opt.get_model();
  const std::optional<Fraction> a = fraction_of(m.eval(p.a, true)), b = fraction_of(m.eval(p.b, true)),
                                c = fraction_of(m.eval(p.c, true));
  if (!a || !b || !c) {
    out.verdict = Verdict::unknown;
    out.certificate += "; the optimum does not fit 64-bit rationals";
    out.seconds = watch.seconds();
    return out;
  }
  out.bound = LinearCoefficients{*a, *b, *c};
  for (std::size_t i = 0; i < worst.size(); ++i) {
    const Fraction s = out.bound->at(worst[i].edges, worst[i].radius, k) - Fraction(static_cast<std::int64_t>(worst[i].time));
    out.total_slack += s;
    if (s.numerator() == 0) out.tight.push_back(i);
  }
  out.certificate += fmt::format("; optimum a = {}, b = {}, c = {}, total slack {}", fraction_text(*a),
                                 fraction_text(*b), fraction_text(*c), fraction_text(out.total_slack));

  // The certificate: no bound meeting the constraints is better.
  z3::solver solver(ctx);
  solver.set(timeout_params(ctx, timeout_ms));
  for (const z3::expr& e : p.constraints) solver.add(e);
  if (objective == Objective::least_slack) {
    solver.add(slack < real_of(ctx, out.total_slack));  // the least slack (not the tie-break) is certified
  } else {
    const z3::expr ea = real_of(ctx, *a), eb = real_of(ctx, *b), ec = real_of(ctx, *c);
    solver.add(p.a < ea || (p.a == ea && p.b < eb) || (p.a == ea && p.b == eb && p.c < ec));
  }
  ProofResult better;
  const Verdict v = check_negation(solver, better);
  out.verdict = v;
  out.certificate += fmt::format("; \"a better bound exists\": {}",
                                 v == Verdict::proved ? std::string("unsat (optimal)")
                                 : v == Verdict::counterexample ? "sat, the optimizer's answer is not optimal: " + better.detail
                                                                : std::string(verdict_name(v)) + " (" + better.detail + ")");
  out.seconds = watch.seconds();
  return out;
}

// Asks for the least a without the necessary conditions.
std::string unconstrained_slope(std::span<const WorstCase> worst, std::uint64_t k, unsigned timeout_ms) {
  z3::context ctx;
  Program p = program(ctx, worst, k, false);
  z3::optimize opt(ctx);
  opt.set(timeout_params(ctx, timeout_ms));
  for (const z3::expr& e : p.constraints) opt.add(e);
  const z3::optimize::handle h = opt.minimize(p.a);
  const z3::check_result answer = opt.check();
  if (answer != z3::sat)
    return fmt::format("least a without the necessary conditions: optimizer answers {}", answer_text(answer));
  std::ostringstream value;
  value << opt.lower(h);
  return fmt::format("least a without the necessary conditions: {} ({})", value.str(),
                     fraction_of(opt.lower(h)) ? "finite" : "unbounded below: c makes up for any slope on finitely many trees");
}

}  // namespace

std::string fraction_text(const Fraction& x) {
  return x.denominator() == 1 ? std::to_string(x.numerator()) : fmt::format("{}/{}", x.numerator(), x.denominator());
}

Fraction LinearCoefficients::at(std::uint64_t edges, std::uint64_t radius, std::uint64_t robots) const {
  return a * Fraction(static_cast<std::int64_t>(edges), static_cast<std::int64_t>(robots)) +
         b * Fraction(static_cast<std::int64_t>(radius)) + c;
}

std::string LinearCoefficients::text() const {
  return fmt::format("({}) e/k + ({}) r + ({})", fraction_text(a), fraction_text(b), fraction_text(c));
}

std::string_view objective_name(Objective objective) {
  return objective == Objective::least_slack ? "least total slack" : "lexicographically least (a, b, c)";
}

LinearBoundResult fit_linear_bound(std::span<const WorstCase> worst, std::uint64_t robots, unsigned timeout_ms) {
  LinearBoundResult r;
  r.robots = robots;
  r.trees = worst.size();
  r.least_slack = fit(worst, robots, Objective::least_slack, timeout_ms);
  r.lexicographic = fit(worst, robots, Objective::lexicographic, timeout_ms);
  r.without_necessary_conditions = unconstrained_slope(worst, robots, timeout_ms);
  return r;
}

std::optional<std::size_t> first_violation(const LinearCoefficients& bound, std::span<const WorstCase> worst,
                                           std::uint64_t robots) {
  for (std::size_t i = 0; i < worst.size(); ++i)
    if (Fraction(static_cast<std::int64_t>(worst[i].time)) > bound.at(worst[i].edges, worst[i].radius, robots))
      return i;
  return std::nullopt;
}

ProofResult check_dominates_lower_bound(const LinearCoefficients& bound, std::uint64_t robots, unsigned timeout_ms) {
  ProofResult result{"linear-bound-valid", fmt::format("k={}", robots), Verdict::unknown, 0, ""};
  z3::context ctx;
  z3::solver solver(ctx);
  solver.set(timeout_params(ctx, timeout_ms));
  const z3::expr e = ctx.real_const("e"), r = ctx.real_const("r");
  const z3::expr one = ctx.real_val(1), two = ctx.real_val(2);
  const z3::expr kk = real_of(ctx, Fraction(static_cast<std::int64_t>(robots)));
  const z3::expr value = real_of(ctx, bound.a) * e / kk + real_of(ctx, bound.b) * r + real_of(ctx, bound.c);
  solver.add(r >= one && e >= r);
  solver.add(value < two * e / kk || value < two * r);
  check_negation(solver, result);
  result.detail = result.verdict == Verdict::proved
                      ? "unsat: the bound is at least max(2e/k, 2r) for all reals e >= r >= 1"
                      : "the bound falls below max(2e/k, 2r) somewhere: " + result.detail;
  return result;
}

std::map<std::pair<std::uint64_t, std::uint64_t>, WorstOfClass> worst_by_class(std::span<const WorstCase> cases) {
  std::map<std::pair<std::uint64_t, std::uint64_t>, WorstOfClass> cells;
  for (const WorstCase& w : cases) {
    WorstOfClass& c = cells[{w.edges, w.radius}];
    ++c.trees;
    c.worst = std::max(c.worst, static_cast<std::uint64_t>(w.time));
  }
  return cells;
}

}  // namespace mrdfs::proofs

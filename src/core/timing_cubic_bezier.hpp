// A cubic-bezier profile's time handles prepared for many evaluations, and a set of them shared by
// the spans of a keyed timing (keyed_timing.hpp).
//
// evaluate(CubicBezierProfile, t) (timing.hpp) redoes on every call what depends on the profile
// alone: the power basis, the flattest point theta0, the cubic re-expanded around it, and a first
// guess by Cardano's formula (a cube root). CubicBezierSolver keeps the first three, and instead of
// the fourth tabulates theta(t) on 64 cells of t, each the quintic Hermite polynomial matching the
// exact theta and its first two derivatives (1 / x' and -x'' / x'^3) at the cell's ends. An
// evaluation takes that guess (1e-13 .. 1e-10 on an ordinary ease), one Newton step, and y and the
// slopes at the root: two divisions, no square or cube root. The step is taken as final only when
// the series of the root bounds what it leaves below 1e-17 in theta and evaluate()'s own bound on
// the rounding of x(theta) - t holds. Where the guess is poorer (the cells next to a point where
// x' = 0, or steep ones next to the ends) up to three steps of the third-order series follow, and
// near a flat point of x, where doubles are not enough, evaluate() is called. So the accuracy is
// evaluate()'s either way (timing.hpp), though the last bits may differ from it.
#pragma once

#include "timing.hpp"

#include <array>
#include <map>
#include <utility>
#include <vector>

namespace mp {

class CubicBezierSolver {
public:
    // The handles of CubicBezierProfile{}.
    CubicBezierSolver();
    // x1, x2 in [0, 1] (validate's range). Cost: 63 solves of x(theta) = t by evaluate()'s exact
    // path on one re-expansion, about 12 microseconds; 3 KB.
    CubicBezierSolver(double x1, double x2);

    double x1() const { return m_x1; }
    double x2() const { return m_x2; }

    // evaluate(p, t) for a profile with this solver's x1 and x2 (asserted in debug builds); y1, y2
    // are the profile's. Precondition: validate(p) is ok.
    TimingSample evaluate(const CubicBezierProfile& p, double t) const;

    bool operator==(const CubicBezierSolver&) const = default;

private:
    // evaluate() from a guess delta = theta - theta0 too far off for one Newton step.
    TimingSample refine(const CubicBezierProfile& p, double t, double delta) const;

    static constexpr int cells = 64;
    // theta(t) on cell j (t in [j, j + 1] / cells) at w = t cells - j: the polynomial
    // c0 + w (c1 + w (c2 + w (c3 + w (c4 + w c5)))).
    struct alignas(16) Cell {
        double c0 = 0.0, c1 = 0.0, c2 = 0.0, c3 = 0.0, c4 = 0.0, c5 = 0.0;
        bool operator==(const Cell&) const = default;
    };

    double m_x1 = 0.0;
    double m_x2 = 0.0;
    double m_theta0 = 0.0; // where x' is smallest
    // x(theta0 + delta) = ((a delta + b) delta + c) delta + d0, in doubles.
    double m_a = 0.0, m_b = 0.0, m_c = 0.0, m_d0 = 0.0;
    double m_error_f = 0.0; // evaluate()'s bound on the rounding of x(theta) - t
    std::array<Cell, cells> m_cells{};
};

// The cubic-bezier spans of a keyed timing as its evaluate() reads them: per span a solver and
// the span's y1, y2 (24 bytes, where its TimingFunction takes 96: random times over 10 000 spans
// miss the caches). One solver per distinct (x1, x2), since a motion uses a few eases over and
// over and smoothing a key changes y1, y2 only. A cache: two sets are equal when every span has
// the same profile, whatever order the solvers were made in (an incremental update and a rebuild
// number them differently).
class CubicBezierSolverSet {
public:
    // `spans` spans, none with a profile.
    void reset(int spans);
    // Span `span` evaluates p (precondition: validate(p) ok), with the solver for (p.x1, p.x2),
    // made now if no span had it. O(log solvers).
    void assign(int span, const CubicBezierProfile& p);
    // Span `span` evaluates its profile with y1, y2 instead (the smoothing's change). O(1).
    // Precondition: assign(span, ...) since the last reset or clear.
    void set_heights(int span, double y1, double y2);
    // Span `span` has no profile (it is not a cubic-bezier).
    void clear(int span);
    // evaluate(p, t) with p the profile of `span`. Precondition: assign(span, p) since the last
    // reset or clear.
    TimingSample evaluate(int span, double t) const {
        const Entry& e = m_spans[static_cast<std::size_t>(span)];
        const CubicBezierSolver& solver = m_solvers[static_cast<std::size_t>(e.solver)];
        return solver.evaluate({solver.x1(), e.y1, solver.x2(), e.y2}, t);
    }
    // The solver of `span`, under the same precondition.
    const CubicBezierSolver& of(int span) const {
        return m_solvers[static_cast<std::size_t>(m_spans[static_cast<std::size_t>(span)].solver)];
    }
    // Solvers held: the ones in use, and those no span uses any more until they outnumber the
    // spans twice (then assign() drops them).
    int solver_count() const { return static_cast<int>(m_solvers.size()); }

    bool operator==(const CubicBezierSolverSet& other) const;

private:
    struct Entry {
        int solver = -1; // an index into m_solvers, -1 for none
        double y1 = 0.0, y2 = 0.0;
    };

    void drop_unused(); // keeps the solvers some span uses, renumbered in the spans' order

    std::vector<CubicBezierSolver> m_solvers;
    std::vector<Entry> m_spans;
    std::map<std::pair<double, double>, int> m_index; // (x1, x2) -> index
};

} // namespace mp

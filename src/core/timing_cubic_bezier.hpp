// A cubic-bezier profile's time handles prepared for many evaluations, and a set of them shared by
// the spans of a keyed timing (keyed_timing.hpp).
//
// evaluate(CubicBezierProfile, t) (timing.hpp) redoes on every call what depends on the profile
// alone: the power basis, the flattest point theta0, the cubic re-expanded around it, and a first
// guess by Cardano's formula (a cube root). CubicBezierSolver keeps the first three, and instead of
// the fourth tabulates theta(t) on 32 cells of t, each a cubic Hermite polynomial from the exact
// theta and its slope 1 / x'(theta) at the cell's ends. An evaluation then takes that guess (about
// 1e-7 on an ordinary ease), one third-order step of the inverted Taylor series of x (the cubic has
// no fourth derivative, so the series' remainder is its only error), and the slopes: one division
// and one square root (up to three steps in the cells next to a point where x' = 0). The step is
// taken only when the series' next term is below 1e-17 in theta and evaluate()'s own bound on the
// rounding of x(theta) - t holds; elsewhere (near a flat point of x, where the guess is poor and
// doubles are not enough) evaluate() is called, so the accuracy is evaluate()'s either way
// (timing.hpp), though the last bits may differ from it.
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
    // x1, x2 in [0, 1] (validate's range). Cost: 31 solves of x(theta) = t by evaluate()'s exact
    // path on one re-expansion, about 6 microseconds.
    CubicBezierSolver(double x1, double x2);

    double x1() const { return m_x1; }
    double x2() const { return m_x2; }

    // evaluate(p, t) for a profile with this solver's x1 and x2 (asserted in debug builds); y1, y2
    // are the profile's. Precondition: validate(p) is ok.
    TimingSample evaluate(const CubicBezierProfile& p, double t) const;

    bool operator==(const CubicBezierSolver&) const = default;

private:
    static constexpr int cells = 32;
    // theta(t) on cell j (t in [j, j + 1] / cells) at w = t cells - j: c0 + w (c1 + w (c2 + w c3)).
    struct alignas(32) Cell {
        double c0 = 0.0, c1 = 0.0, c2 = 0.0, c3 = 0.0;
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

// The solvers of a keyed timing's cubic-bezier spans: one per distinct (x1, x2), since a motion
// uses a few eases over and over (smoothing a key changes y1, y2 only), each span pointing at its
// own. A cache: two sets are equal when every span has a solver for the same handles, whatever
// order the solvers were made in (an incremental update and a rebuild number them differently).
class CubicBezierSolverSet {
public:
    // `spans` spans, none with a solver.
    void reset(int spans);
    // Span `span` uses the solver for (x1, x2), made now if no span had it. O(log solvers).
    void assign(int span, double x1, double x2);
    // Span `span` has no solver (its profile is not a cubic-bezier).
    void clear(int span);
    // The solver of `span`. Precondition: assign(span, ...) since the last reset or clear.
    const CubicBezierSolver& of(int span) const {
        return m_solvers[static_cast<std::size_t>(m_of_span[static_cast<std::size_t>(span)])];
    }
    // Solvers held: the ones in use, and those no span uses any more until they outnumber the
    // spans twice (then assign() drops them).
    int solver_count() const { return static_cast<int>(m_solvers.size()); }

    bool operator==(const CubicBezierSolverSet& other) const;

private:
    void drop_unused(); // keeps the solvers some span uses, renumbered in the spans' order

    std::vector<CubicBezierSolver> m_solvers;
    std::vector<int> m_of_span;                       // an index into m_solvers, -1 for none
    std::map<std::pair<double, double>, int> m_index; // (x1, x2) -> index
};

} // namespace mp

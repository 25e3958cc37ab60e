//! The system trait the integrators solve.

/// A first-order system `dy/dt = f(t, y)` with optional switching functions.
///
/// Implementations must not allocate in [`OdeSystem::rhs`]: it is called millions of times.
pub trait OdeSystem {
    /// Number of state components.
    fn dimension(&self) -> usize;

    /// Writes `f(t, y)` into `dydt` (both of length [`OdeSystem::dimension`]).
    fn rhs(&self, t: f64, y: &[f64], dydt: &mut [f64]);

    /// Number of switching functions (default: none).
    fn event_count(&self) -> usize {
        0
    }

    /// Writes the switching functions `g_i(t, y)` into `g` (length [`OdeSystem::event_count`]).
    /// A change of sign of `g_i` along the solution is an event.
    fn switching(&self, _t: f64, _y: &[f64], _g: &mut [f64]) {}

    /// Switching function `i` alone at (t, y), as [`OdeSystem::switching`] writes it to
    /// `g[i]`, to the bit; `g` (length [`OdeSystem::event_count`]) is scratch. The event
    /// refinement asks for one function on each iteration; the default evaluates them all,
    /// and a system whose functions are dear to evaluate may compute only the one asked for.
    fn switching_one(&self, t: f64, y: &[f64], i: usize, g: &mut [f64]) -> f64 {
        self.switching(t, y, g);
        g[i]
    }

    /// Number of leading components the right-hand side reads (default: all). The components
    /// after them are quadratures, integrals of functions of the others that nothing reads
    /// back (an energy audit, say); the Runge-Kutta methods skip them when forming the
    /// intermediate stage states.
    fn coupled_dimension(&self) -> usize {
        self.dimension()
    }

    /// The components the switching functions read, if only some (default: all). The event
    /// search then interpolates only these.
    fn switching_reads(&self) -> Option<&[usize]> {
        None
    }

    /// Whether switching function `index` is one constant of one sign, whatever the state
    /// (default: no): a function a configuration leaves unused, say. The event search then
    /// skips it, where it would otherwise sample it and find no sign change.
    fn switching_is_constant(&self, _index: usize) -> bool {
        false
    }

    /// Whether to search between samples for a pair of sign changes of `g_index` that leaves
    /// no trace at the samples (default: yes). Switching functions whose hidden pairs do not
    /// matter can opt out to save the golden-section searches.
    fn search_hidden_crossings(&self, _index: usize) -> bool {
        true
    }
}

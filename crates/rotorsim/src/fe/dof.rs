//! The degree-of-freedom layout shared by every finite-element analysis.
//!
//! Node `n` (numbered from 0 at the left end of the first shaft section) owns the five global
//! indices `5 n .. 5 n + 5`, in this order:
//!
//! | offset | name | meaning |
//! |---|---|---|
//! | 0 | [`X`] | lateral displacement x (m) |
//! | 1 | [`Y`] | lateral displacement y (m); gravity acts along -y |
//! | 2 | [`ALPHA`] | tilt alpha, a right-handed rotation about x (rad): dy/dz = -alpha |
//! | 3 | [`BETA`] | tilt beta, a right-handed rotation about y (rad): dx/dz = beta |
//! | 4 | [`TORSION`] | torsional rotation about the shaft axis z (rad) |
//!
//! This is ROSS's node layout (x, y, z, alpha, beta, theta) without the axial z. When the rotor
//! has a motor, its rotation is one more DOF, the last one (index `5 N` for `N` nodes). The
//! torsional DOFs are deflections measured from a rigid-body rotation; a transient model that
//! makes the rotor angle a DOF adds it beside these (the linear matrices do not change).

/// DOFs per node.
pub const DOFS_PER_NODE: usize = 5;
/// Offset of the lateral displacement x.
pub const X: usize = 0;
/// Offset of the lateral displacement y.
pub const Y: usize = 1;
/// Offset of the tilt about x.
pub const ALPHA: usize = 2;
/// Offset of the tilt about y.
pub const BETA: usize = 3;
/// Offset of the torsional rotation.
pub const TORSION: usize = 4;

/// Global index of DOF `offset` (one of the constants above) at `node`.
#[inline]
pub fn index(node: usize, offset: usize) -> usize {
    DOFS_PER_NODE * node + offset
}

/// Whether global index `i` is a torsional DOF (a node's torsion or the motor) in a rotor of
/// `nodes` nodes.
#[inline]
pub fn is_torsional(i: usize, nodes: usize) -> bool {
    i >= DOFS_PER_NODE * nodes || i % DOFS_PER_NODE == TORSION
}

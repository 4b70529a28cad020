//! Exact solutions used as test oracles for the SPH solver ("verification
//! against exact solutions", docs/physics.md §4).
//!
//! - [`ideal_gas_riemann`]: Toro's exact Riemann solver for an ideal gas
//!   (Toro, *Riemann Solvers and Numerical Methods for Fluid Dynamics*, ch. 4);
//!   the Sod tube of docs/physics.md §4.1.
//! - [`hugoniot`]: the steady-shock state of a linear Us–up material
//!   (docs/physics.md §2, §4.2).
//! - [`noh`]: the Noh implosion (Noh 1987; docs/physics.md §4.3).
//! - [`rarefaction`]: two rarefactions meeting in a heated Mie–Grüneisen slab
//!   (docs/physics.md §4.5(a)).
//!
//! All quantities are SI except for the ideal-gas problems, which are
//! dimensionless as in their definitions.

pub mod hugoniot;
pub mod ideal_gas_riemann;
pub mod noh;
pub mod rarefaction;

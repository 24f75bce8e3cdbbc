//! The multibody model of a pair (`bevelforge simulate --model multibody`):
//! two rigid gears turning about their axes (`bodies`) on rigid joints or
//! compliant bearings (`bearings`), in the nominal mounting or with
//! mounting errors, driven and loaded by the `[simulation]` expressions,
//! meshing through penalty contact between the exact flanks sliced along
//! the face (`contact`, from the tooth contact analysis of
//! `kinematics::tca`), with the ADAMS IMPACT, RecurDyn and Hertz force laws
//! (`forces`) and Coulomb friction with a stiction transition (`friction`);
//! set up as equations of motion by `setup`, run on the shared core of
//! `simcore` by `run` (as `dynamics` names its files), written by the job layer (`jobs::simulate_multibody`). Units inside:
//! SI (m, kg, s, N, rad); the force laws take mm, as their sources do.

pub mod bearings;
pub mod bodies;
pub mod contact;
pub mod fe_stiffness;
pub mod forces;
pub mod friction;
pub mod plot;
pub mod run;
pub mod setup;

pub use setup::SetupError;

#[cfg(test)]
mod tests;

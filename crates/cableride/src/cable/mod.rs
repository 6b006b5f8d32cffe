//! Cable models, grouped by kind.
//!
//! - [`statics`]: the cable at rest.
//!   - [`catenary`]: inextensible catenary statics (level and inclined spans).
//!   - [`elastic`]: elastic catenary (Irvine), exact static deflection under a point load.
//!   - [`irvine`]: Irvine's linear theory: λ², natural frequencies, point-load deflection.
//! - [`ranges`]: the physical ranges of cable and load inputs.
//! - [`moving_load`]: the cable under the moving robot.
//!   - [`conductor`]: conductor and moving-load inputs and the thesis's presets.
//!   - [`case`]: a validated conductor-and-load case built from a preset and overrides.
//!   - [`response`]: one moving-load response API for every model ([`ResponseModel`]).
//!   - [`two_spring`]: the thesis's two spring-mass model and its moving-load response.
//!   - [`beam`]: simply supported beam under a moving load (corrected thesis eqs. 17–19).
//!   - [`taut_string`]: taut string under a moving load.
//!   - [`modal`]: the exact modal moving-force / moving-mass solver behind the beam and string.
//!   - [`lumped`]: geometrically nonlinear lumped-mass cable carrying a moving mass.
//!   - [`compare`]: deflection-under-the-load trajectories and RMSE between models.
//!   - [`study`]: the span × speed × distance comparison sweep and the reference-cable study.
//!
//! Every submodule is re-exported here, so `cableride::cable::two_spring::…` and
//! `cableride::cable::Catenary` keep working.

pub mod moving_load;
pub mod ranges;
pub mod statics;

pub use moving_load::{
    beam, case, compare, conductor, lumped, modal, response, study, taut_string, two_spring,
};
pub use statics::{catenary, elastic, irvine};

pub use catenary::Catenary;
pub use elastic::{CableProperties, ElasticCatenary};
pub use response::ResponseModel;

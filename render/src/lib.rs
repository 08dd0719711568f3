//! Pictures of recorded ODIN runs: offscreen wgpu scenes (no window, works on Mesa's
//! llvmpipe) and plotters figures (PNG and SVG) in the style of the paper's Figures 5–10.
//!
//! Input is the master's per-run CSV (`out/<case>_<controller>.csv`), read by header name
//! into a [`Trajectory`]. [`scene::render_scene`] draws the 3D view, [`plots::write_figures`]
//! writes the 2D figures, and [`cli::run`] is the `render` subcommand of `odin-sim`.
//!
//! Frames: the data are NED (x north, y east, z down). The scene is drawn in a right-handed,
//! y-up render frame, `render = (x_ned, -z_ned, y_ned)` ([`frame::ned_to_render`]), so depth
//! increases downward on screen. See `docs/render.md`.

pub mod cli;
mod error;
pub mod frame;
pub mod plots;
pub mod scene;
mod synthetic;
mod trajectory;

pub use error::RenderError;
pub use trajectory::Trajectory;

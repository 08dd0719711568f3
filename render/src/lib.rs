//! Pictures of recorded ODIN runs: offscreen wgpu scenes (no window, works on Mesa's
//! llvmpipe) and plotters figures (PNG and SVG) in the style of the paper's Figures 5–10.
//!
//! Input is a [`Trajectory`]: the master's per-run CSV (`out/<case>_<controller>.csv`) read by
//! header name, or a run the caller has in memory (`odin-sim run` hands over the master's).
//! [`scene::render_scene`] draws the 3D view, [`plots::write_figures`] writes the 2D figures, and
//! [`draw::draw`] does both for many runs (what `odin-sim render` and `odin-sim run` call). The
//! library parses no arguments and prints nothing.
//!
//! Frames: the data are NED (x north, y east, z down). The scene is drawn in a right-handed,
//! y-up render frame, `render = (x_ned, -z_ned, y_ned)` ([`frame::ned_to_render`]), so depth
//! increases downward on screen. See `docs/render.md`.

pub mod draw;
mod error;
mod folder;
pub mod frame;
pub mod plots;
pub mod scene;
mod synthetic;
mod trajectory;

pub use error::RenderError;
pub use trajectory::Trajectory;

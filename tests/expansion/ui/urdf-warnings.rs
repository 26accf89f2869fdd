// The URDF form's warnings (here denied, so that they show): a joint off the chain held
// at 0, nearly parallel axes and an axis that is not of unit length, each at its
// line:column in the URDF, on the `urdf` string.
#![deny(deprecated)]

#[denavit::robot(urdf = "tests/ui/calibrated.urdf", tip = "forearm")]
struct Calibrated;

fn main() {}

// A URDF value that is not what the format wants: the file's line:column.
#[denavit::robot(urdf = "tests/ui/twodofs-bad-xyz.urdf", tip = "Tip")]
struct TwoDofs;

fn main() {}

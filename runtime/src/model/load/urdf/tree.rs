//! The tree of a URDF and the chain in it: the joints from a root link down to a tip
//! link, and for every link below the root the chain link that carries it and its pose
//! at q = 0. A link is carried by the link of the last movable chain joint above it;
//! movable joints off the chain are held at 0 on the way (a gripper's fingers).

use std::collections::HashMap;
use std::ops::Range;

use nalgebra::Isometry3;

use super::super::errors::LoadErrorKind;
use super::super::raw::Problem;
use super::xml::{JointType, Urdf};

/// A chain from `root` to `tip` and what each chain link carries.
#[derive(Debug)]
pub(super) struct Chain {
    /// Every joint from root to tip (indices into `Urdf::joints`), in order.
    pub(super) path: Vec<usize>,
    /// The movable ones among them: the table's rows, in order.
    pub(super) movable: Vec<usize>,
    /// Per link (index into `Urdf::links`), for the links below the root: the chain
    /// link that carries it (0: the root, k: the child of the k-th movable joint) and
    /// its pose in the root frame at q = 0.
    pub(super) placement: Placements,
    /// The root and tip links (indices into `Urdf::links`).
    pub(super) root: usize,
    pub(super) tip: usize,
    /// Movable joints off the chain on a moving link, held at 0 (indices into
    /// `Urdf::joints`).
    pub(super) held: Vec<usize>,
}

/// What stops a chain: a problem in the text, or in the root and tip asked for.
#[derive(Debug)]
pub(super) enum Fault {
    Text(Problem),
    Argument(String),
}

/// Per link: the chain link that carries it and its pose at q = 0 (`None` above the root).
type Placements = Vec<Option<(usize, Isometry3<f64>)>>;

/// The tree's indices: link by name, and the joint whose child each link is.
struct Tree<'u> {
    urdf: &'u Urdf,
    link: HashMap<&'u str, usize>,
    parent_joint: Vec<Option<usize>>,
}

/// The chain of `urdf` from `root` (default: its root link) to `tip`.
///
/// # Errors
/// Every structural problem: duplicate names, a joint naming a link that does not
/// exist, a link that is the child of two joints, a cycle; then an unknown root or tip
/// (with the nearest names), a tip not below the root, a mimic, floating or planar joint
/// on the chain.
pub(super) fn chain(urdf: &Urdf, root: Option<&str>, tip: &str) -> Result<Chain, Vec<Fault>> {
    let tree = Tree::new(urdf)?;
    let root = match root {
        Some(name) => tree.find(name)?,
        None => tree.root()?,
    };
    let tip = tree.find(tip)?;
    let path = tree.path(root, tip)?;
    let on_chain = |j: usize| path.contains(&j);
    let faults: Vec<Fault> = path.iter().filter_map(|&j| tree.unsupported(j)).collect();
    if !faults.is_empty() {
        return Err(faults);
    }
    let movable: Vec<usize> = path.iter().copied().filter(|&j| urdf.joints[j].kind.is_movable()).collect();
    let (placement, held) = tree.placements(root, &movable, &on_chain);
    Ok(Chain { path, movable, placement, root, tip, held })
}

impl<'u> Tree<'u> {
    fn new(urdf: &'u Urdf) -> Result<Self, Vec<Fault>> {
        let mut faults = Vec::new();
        let mut link = HashMap::new();
        for (i, l) in urdf.links.iter().enumerate() {
            if link.insert(l.name.as_str(), i).is_some() {
                faults.push(text(l.span.clone(), format!("duplicate link name `{}`", l.name)));
            }
        }
        let mut joint_names = HashMap::new();
        let mut parent_joint: Vec<Option<usize>> = vec![None; urdf.links.len()];
        for (j, joint) in urdf.joints.iter().enumerate() {
            if joint_names.insert(joint.name.as_str(), j).is_some() {
                faults.push(text(joint.span.clone(), format!("duplicate joint name `{}`", joint.name)));
            }
            let known = |name: &str, span: &Range<usize>, which: &str| match link.get(name) {
                Some(&l) => Ok(l),
                None => Err(text(span.clone(), format!("joint `{}`: {which} link `{name}` does not exist{}", joint.name, nearest(urdf, name)))),
            };
            if let Err(f) = known(&joint.parent, &joint.parent_span, "parent") {
                faults.push(f);
            }
            match known(&joint.child, &joint.child_span, "child") {
                Ok(c) => match parent_joint[c] {
                    Some(other) => faults.push(text(
                        joint.child_span.clone(),
                        format!("link `{}` is the child of two joints, `{}` and `{}`; a URDF is a tree", joint.child, urdf.joints[other].name, joint.name),
                    )),
                    None => parent_joint[c] = Some(j),
                },
                Err(f) => faults.push(f),
            }
        }
        let tree = Self { urdf, link, parent_joint };
        if faults.is_empty() {
            faults.extend(tree.cycle());
        }
        if faults.is_empty() {
            Ok(tree)
        } else {
            Err(faults)
        }
    }

    /// A joint on a cycle of parent links, if there is one.
    fn cycle(&self) -> Option<Fault> {
        (0..self.urdf.links.len()).find_map(|start| {
            let mut link = start;
            for _ in 0..=self.urdf.joints.len() {
                let j = self.parent_joint[link]?;
                link = self.link[self.urdf.joints[j].parent.as_str()];
            }
            let j = self.parent_joint[link]?;
            let joint = &self.urdf.joints[j];
            Some(text(joint.span.clone(), format!("joint `{}` closes a cycle of links through `{}`; a URDF is a tree", joint.name, joint.child)))
        })
    }

    /// The link named `name`.
    fn find(&self, name: &str) -> Result<usize, Vec<Fault>> {
        self.link.get(name).copied().ok_or_else(|| vec![Fault::Argument(format!("unknown link `{name}`{}", nearest(self.urdf, name)))])
    }

    /// The one link that is no joint's child.
    fn root(&self) -> Result<usize, Vec<Fault>> {
        let roots: Vec<usize> = (0..self.urdf.links.len()).filter(|&l| self.parent_joint[l].is_none()).collect();
        match roots[..] {
            [root] => Ok(root),
            [] => Err(vec![Fault::Argument("the URDF has no link (or no root link)".to_owned())]),
            _ => {
                let names: Vec<String> = roots.iter().take(4).map(|&l| format!("`{}`", self.urdf.links[l].name)).collect();
                Err(vec![Fault::Argument(format!("the URDF has {} root links ({}); name the chain's root", roots.len(), names.join(", ")))])
            }
        }
    }

    /// The joints from `root` down to `tip`, in chain order.
    fn path(&self, root: usize, tip: usize) -> Result<Vec<usize>, Vec<Fault>> {
        let mut path = Vec::new();
        let mut link = tip;
        while link != root {
            let Some(j) = self.parent_joint[link] else {
                let (tip, root) = (&self.urdf.links[tip].name, &self.urdf.links[root].name);
                return Err(vec![Fault::Argument(format!("link `{tip}` is not below link `{root}`; the tip must be a descendant of the root"))]);
            };
            path.push(j);
            link = self.link[self.urdf.joints[j].parent.as_str()];
        }
        path.reverse();
        Ok(path)
    }

    /// Why chain joint `j` cannot be a row, if it cannot.
    fn unsupported(&self, j: usize) -> Option<Fault> {
        let joint = &self.urdf.joints[j];
        if let Some(span) = &joint.mimic {
            return Some(text(span.clone(), format!("joint `{}` on the chain is a mimic joint; expected an independent joint (a mimic joint has no variable of its own)", joint.name)));
        }
        let kind = match joint.kind {
            JointType::Floating => "floating",
            JointType::Planar => "planar",
            _ => return None,
        };
        Some(text(joint.kind_span.clone(), format!("joint `{}` on the chain is {kind}; expected revolute, continuous, prismatic or fixed", joint.name)))
    }

    /// Every link below `root` with its carrier and pose at q = 0, and the movable joints
    /// off the chain that a moving link carries (held at 0).
    fn placements(&self, root: usize, movable: &[usize], on_chain: &dyn Fn(usize) -> bool) -> (Placements, Vec<usize>) {
        let mut placement = vec![None; self.urdf.links.len()];
        let mut held = Vec::new();
        placement[root] = Some((0, Isometry3::identity()));
        let mut stack = vec![root];
        while let Some(parent) = stack.pop() {
            let Some((owner, pose)) = placement[parent] else { continue };
            for (j, joint) in self.urdf.joints.iter().enumerate().filter(|(_, j)| self.link[j.parent.as_str()] == parent) {
                let child = self.link[joint.child.as_str()];
                let owner = match movable.iter().position(|&m| m == j) {
                    Some(k) => k + 1,
                    None => owner,
                };
                if joint.kind.is_movable() && !on_chain(j) && owner > 0 {
                    held.push(j);
                }
                placement[child] = Some((owner, pose * joint.origin));
                stack.push(child);
            }
        }
        held.sort_unstable();
        (placement, held)
    }
}

fn text(span: Range<usize>, message: String) -> Fault {
    Fault::Text(Problem { span, message, kind: LoadErrorKind::Value })
}

/// `; the nearest names: `a`, `b`, `c`` (up to three links, closest first), or nothing
/// for a URDF without links.
fn nearest(urdf: &Urdf, name: &str) -> String {
    let mut names: Vec<(usize, &str)> = urdf.links.iter().map(|l| (strsim::levenshtein(name, &l.name), l.name.as_str())).collect();
    names.sort_unstable();
    names.dedup();
    let list: Vec<String> = names.iter().take(3).map(|(_, n)| format!("`{n}`")).collect();
    if list.is_empty() {
        String::new()
    } else {
        format!("; the nearest names: {}", list.join(", "))
    }
}

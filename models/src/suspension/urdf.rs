//! Reading a [`Suspension`] from a URDF file's text: the standard elements with urdf-rs, the
//! Drake and mrsim extension elements (`frame`, `drake:linear_bushing_rpy`,
//! `drake:ball_constraint`, `mrsim:mr_damper`, `mrsim:accelerometer`) in a second XML pass, since
//! urdf-rs drops elements it does not know.

use super::{CoilSpring, DamperSpec, LegLink, Payload, Suspension, SuspensionSpec};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use std::collections::HashMap;

const DRAKE: &str = "http://drake.mit.edu";
const MRSIM: &str = "urn:mrsim:urdf:1";

/// An error in a suspension URDF, naming the file and, where there is one, the element.
#[derive(Debug, thiserror::Error)]
pub enum SuspensionError {
    /// The file is not well-formed XML or not valid URDF.
    #[error("{file}: {message}")]
    Syntax {
        /// File name or path.
        file: String,
        /// What the parser reported.
        message: String,
    },
    /// An element is inconsistent or unphysical.
    #[error("{file}: {element}: {message}")]
    Element {
        /// File name or path.
        file: String,
        /// The offending element, e.g. `<link name="cabinet">`.
        element: String,
        /// What is wrong.
        message: String,
    },
    /// A damper data set could not be loaded.
    #[error(transparent)]
    DataSet(#[from] crate::damper::DataSetError),
}

fn pose(xyz: [f64; 3], rpy: [f64; 3]) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(xyz[0], xyz[1], xyz[2]),
        UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
    )
}

fn parse_vec3(text: &str) -> Option<[f64; 3]> {
    let v: Vec<f64> = text.split_whitespace().map(|t| t.parse().ok()).collect::<Option<_>>()?;
    (v.len() == 3 && v.iter().all(|x| x.is_finite())).then(|| [v[0], v[1], v[2]])
}

struct Reader<'a> {
    file: &'a str,
}

impl Reader<'_> {
    fn err(&self, element: impl Into<String>, message: impl Into<String>) -> SuspensionError {
        SuspensionError::Element {
            file: self.file.to_string(),
            element: element.into(),
            message: message.into(),
        }
    }

    fn attr<'n>(
        &self,
        node: roxmltree::Node<'n, '_>,
        name: &str,
    ) -> Result<&'n str, SuspensionError> {
        node.attribute(name)
            .ok_or_else(|| self.err(describe(node), format!("missing attribute `{name}`")))
    }

    fn vec3_attr(
        &self,
        node: roxmltree::Node,
        name: &str,
        default: Option<[f64; 3]>,
    ) -> Result<[f64; 3], SuspensionError> {
        match (node.attribute(name), default) {
            (None, Some(d)) => Ok(d),
            (None, None) => Err(self.err(describe(node), format!("missing attribute `{name}`"))),
            (Some(t), _) => parse_vec3(t).ok_or_else(|| {
                self.err(
                    describe(node),
                    format!("`{name}` must be three finite numbers, got \"{t}\""),
                )
            }),
        }
    }

    /// The single child element of `node` with local name `name` in namespace `ns`.
    fn child<'n, 'i>(
        &self,
        node: roxmltree::Node<'n, 'i>,
        ns: &str,
        name: &str,
    ) -> Result<roxmltree::Node<'n, 'i>, SuspensionError> {
        node.children()
            .find(|c| {
                c.is_element()
                    && c.tag_name().name() == name
                    && c.tag_name().namespace() == Some(ns)
            })
            .ok_or_else(|| self.err(describe(node), format!("missing child element `{name}`")))
    }
}

fn describe(node: roxmltree::Node) -> String {
    let tag = node.tag_name();
    let prefix = match tag.namespace() {
        Some(DRAKE) => "drake:",
        Some(MRSIM) => "mrsim:",
        _ => "",
    };
    match node.attribute("name") {
        Some(n) => format!("<{prefix}{} name=\"{n}\">", tag.name()),
        None => format!("<{prefix}{}>", tag.name()),
    }
}

/// Each `<frame>` element's name, mapped to the link it is fixed to and its pose in that link.
type Frames<'a> = HashMap<&'a str, (&'a str, Isometry3<f64>)>;

/// The child elements of `root` with local name `name` in namespace `ns`.
fn elements<'a, 'i>(
    root: roxmltree::Node<'a, 'i>,
    ns: &'static str,
    name: &'static str,
) -> impl Iterator<Item = roxmltree::Node<'a, 'i>> {
    root.children().filter(move |c| {
        c.is_element() && c.tag_name().name() == name && c.tag_name().namespace() == Some(ns)
    })
}

/// The global pose of link `l` at zero joint positions, memoized in `global`; `depth` counts the
/// joints walked so far, and `None` after 10 000 of them means `l` lies on a joint cycle.
fn resolve<'a>(
    l: &'a str,
    parent_joint: &HashMap<&str, &'a urdf_rs::Joint>,
    global: &mut HashMap<&'a str, Isometry3<f64>>,
    depth: usize,
) -> Option<Isometry3<f64>> {
    if let Some(p) = global.get(l) {
        return Some(*p);
    }
    let p = match parent_joint.get(l) {
        None => Isometry3::identity(),
        Some(j) if depth < 10_000 => {
            resolve(&j.parent.link, parent_joint, global, depth + 1)?
                * pose(j.origin.xyz.0, j.origin.rpy.0)
        }
        Some(_) => return None,
    };
    global.insert(l, p);
    Some(p)
}

/// What the steps of [`SuspensionSpec::from_urdf`] share: the parsed URDF's link tree at
/// equilibrium, with its floor and payload found, and the XML document's root element for the
/// extension elements.
struct Tree<'a, 'i> {
    /// Reports errors against the file.
    r: Reader<'a>,
    /// The `<robot>` element of the XML document.
    root: roxmltree::Node<'a, 'i>,
    /// The URDF's links by name.
    links: HashMap<&'a str, &'a urdf_rs::Link>,
    /// The URDF's joints by name.
    joints: HashMap<&'a str, &'a urdf_rs::Joint>,
    /// Each link's parent joint; the floor has none.
    parent_joint: HashMap<&'a str, &'a urdf_rs::Joint>,
    /// Each link's pose in the world (floor) frame at zero joint positions.
    global: HashMap<&'a str, Isometry3<f64>>,
    /// The root link.
    floor: &'a str,
    /// The child link of the floating joint.
    payload_name: &'a str,
    /// The payload link's pose in the world frame at equilibrium.
    payload_pose: Isometry3<f64>,
}

impl<'a, 'i> Tree<'a, 'i> {
    /// Checks the link tree of `robot`, resolves every link's global pose and finds the floor
    /// (the root) and the payload (on the one floating joint from the floor).
    fn new(
        r: Reader<'a>,
        robot: &'a urdf_rs::Robot,
        root: roxmltree::Node<'a, 'i>,
    ) -> Result<Self, SuspensionError> {
        // Global poses of every link at zero joint positions (the equilibrium configuration).
        let links: HashMap<&str, &urdf_rs::Link> =
            robot.links.iter().map(|l| (l.name.as_str(), l)).collect();
        let parent_joint = Self::parent_joints(&r, robot, &links)?;
        let floor = Self::find_floor(&r, robot, &parent_joint)?;
        let global = Self::global_poses(&r, robot, &parent_joint)?;

        // Payload: the child of the one floating joint from the floor.
        let payload_name = Self::find_payload(&r, robot, floor)?;
        let payload_pose = global[payload_name];
        let joints: HashMap<&str, &urdf_rs::Joint> =
            robot.joints.iter().map(|j| (j.name.as_str(), j)).collect();
        Ok(Tree { r, root, links, joints, parent_joint, global, floor, payload_name, payload_pose })
    }

    /// Each link's parent joint, checking that every joint names known links and that no link
    /// has two parent joints.
    fn parent_joints(
        r: &Reader<'_>,
        robot: &'a urdf_rs::Robot,
        links: &HashMap<&'a str, &'a urdf_rs::Link>,
    ) -> Result<HashMap<&'a str, &'a urdf_rs::Joint>, SuspensionError> {
        let mut parent_joint: HashMap<&str, &urdf_rs::Joint> = HashMap::new();
        for j in &robot.joints {
            for l in [&j.parent.link, &j.child.link] {
                if !links.contains_key(l.as_str()) {
                    return Err(r.err(
                        format!("<joint name=\"{}\">", j.name),
                        format!("names the unknown link `{l}`"),
                    ));
                }
            }
            if parent_joint.insert(j.child.link.as_str(), j).is_some() {
                return Err(r.err(
                    format!("<link name=\"{}\">", j.child.link),
                    "has two parent joints; URDF is a tree",
                ));
            }
        }
        Ok(parent_joint)
    }

    /// The one link without a parent joint: the floor.
    fn find_floor(
        r: &Reader<'_>,
        robot: &'a urdf_rs::Robot,
        parent_joint: &HashMap<&'a str, &'a urdf_rs::Joint>,
    ) -> Result<&'a str, SuspensionError> {
        let roots: Vec<&str> = robot
            .links
            .iter()
            .map(|l| l.name.as_str())
            .filter(|l| !parent_joint.contains_key(l))
            .collect();
        let [floor] = roots[..] else {
            return Err(r.err(
                "<robot>",
                format!("needs exactly one root link (the floor), found {roots:?}"),
            ));
        };
        Ok(floor)
    }

    /// Every link's global pose at zero joint positions, rejecting links on a joint cycle.
    fn global_poses(
        r: &Reader<'_>,
        robot: &'a urdf_rs::Robot,
        parent_joint: &HashMap<&'a str, &'a urdf_rs::Joint>,
    ) -> Result<HashMap<&'a str, Isometry3<f64>>, SuspensionError> {
        let mut global: HashMap<&str, Isometry3<f64>> = HashMap::new();
        for l in robot.links.iter() {
            resolve(&l.name, parent_joint, &mut global, 0).ok_or_else(|| {
                r.err(format!("<link name=\"{}\">", l.name), "lies on a joint cycle")
            })?;
        }
        Ok(global)
    }

    /// The payload link: the child of the one floating joint, which must start at the floor.
    fn find_payload(
        r: &Reader<'_>,
        robot: &'a urdf_rs::Robot,
        floor: &str,
    ) -> Result<&'a str, SuspensionError> {
        let floating: Vec<&urdf_rs::Joint> = robot
            .joints
            .iter()
            .filter(|j| matches!(j.joint_type, urdf_rs::JointType::Floating))
            .collect();
        let [float] = floating[..] else {
            return Err(r.err(
                "<robot>",
                format!(
                    "needs exactly one floating joint carrying the payload, found {}",
                    floating.len()
                ),
            ));
        };
        if float.parent.link != floor {
            return Err(r.err(
                format!("<joint name=\"{}\">", float.name),
                "the floating joint must start at the floor (root) link",
            ));
        }
        Ok(float.child.link.as_str())
    }

    /// A point given in `link`'s frame, expressed in the payload frame at equilibrium.
    fn in_payload(&self, link: &str, p: Isometry3<f64>) -> Isometry3<f64> {
        self.payload_pose.inverse() * self.global[link] * p
    }

    /// The payload's mass, inertia and CG, and the size and centre of its first box visual
    /// (zero without one).
    fn read_payload(&self) -> Result<(Payload, [f64; 3], [f64; 3]), SuspensionError> {
        let r = &self.r;
        let payload_name = self.payload_name;
        let payload_link = self.links[payload_name];
        let payload_elem = format!("<link name=\"{payload_name}\">");
        let inertial = &payload_link.inertial;
        if !inertial.mass.value.is_finite() || inertial.mass.value <= 0.0 {
            return Err(r.err(
                &payload_elem,
                format!("payload mass must be positive, got {}", inertial.mass.value),
            ));
        }
        let i = &inertial.inertia;
        let rot = pose([0.0; 3], inertial.origin.rpy.0).rotation.to_rotation_matrix();
        let tensor = rot.matrix()
            * nalgebra::Matrix3::new(i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz)
            * rot.matrix().transpose();
        if tensor.symmetric_eigenvalues().iter().any(|&e| e.is_nan() || e <= 0.0) {
            return Err(r.err(&payload_elem, "payload inertia must be positive definite"));
        }
        let payload = Payload {
            mass_kg: inertial.mass.value,
            inertia_kg_m2: tensor.transpose().into(),
            cg_m: inertial.origin.xyz.0.into(),
        };
        let (payload_size_m, payload_box_center_m) = payload_link
            .visual
            .iter()
            .find_map(|v| match &v.geometry {
                urdf_rs::Geometry::Box { size } => Some((size.0, v.origin.xyz.0)),
                _ => None,
            })
            .unwrap_or(([0.0; 3], [0.0; 3]));
        Ok((payload, payload_size_m, payload_box_center_m))
    }

    /// The `<frame>` elements, each on a known link.
    fn read_frames(&self) -> Result<Frames<'a>, SuspensionError> {
        let r = &self.r;
        let mut frames: Frames<'a> = HashMap::new();
        for f in self.root.children().filter(|c| {
            c.is_element() && c.tag_name().name() == "frame" && c.tag_name().namespace().is_none()
        }) {
            let name = r.attr(f, "name")?;
            let link = r.attr(f, "link")?;
            if !self.links.contains_key(link) {
                return Err(r.err(describe(f), format!("names the unknown link `{link}`")));
            }
            frames.insert(
                name,
                (
                    link,
                    pose(
                        r.vec3_attr(f, "xyz", Some([0.0; 3]))?,
                        r.vec3_attr(f, "rpy", Some([0.0; 3]))?,
                    ),
                ),
            );
        }
        Ok(frames)
    }

    /// The coil springs: each `drake:linear_bushing_rpy` between a floor frame (A) and a payload
    /// frame (C) of `frames`.
    fn read_springs(&self, frames: &Frames<'a>) -> Result<Vec<CoilSpring>, SuspensionError> {
        let r = &self.r;
        let (floor, payload_name) = (self.floor, self.payload_name);
        let mut springs = Vec::new();
        for b in elements(self.root, DRAKE, "linear_bushing_rpy") {
            let frame = |tag: &str| -> Result<(&str, Isometry3<f64>), SuspensionError> {
                let c = r.child(b, DRAKE, tag)?;
                let name = r.attr(c, "name")?;
                frames.get(name).copied().ok_or_else(|| {
                    r.err(describe(b), format!("`{tag}` names the unknown frame `{name}`"))
                })
            };
            let (link_a, pose_a) = frame("bushing_frameA")?;
            let (link_c, pose_c) = frame("bushing_frameC")?;
            if link_a != floor || link_c != payload_name {
                return Err(r.err(describe(b), format!("a coil spring must join a frame on `{floor}` (A) to a frame on `{payload_name}` (C), got `{link_a}` and `{link_c}`")));
            }
            let k = r.vec3_attr(r.child(b, DRAKE, "bushing_force_stiffness")?, "value", None)?;
            if k.iter().any(|&v| v < 0.0) || k[2] <= 0.0 {
                return Err(r.err(describe(b), format!("spring stiffness must be non-negative with a positive axial value, got {k:?}")));
            }
            if (k[0] - k[1]).abs() > 1e-9 * k[0].abs().max(1.0) {
                return Err(r.err(describe(b), "a coil spring's two lateral stiffnesses (x, y of frame A) must be equal (4.12)"));
            }
            let a = self.in_payload(link_a, pose_a);
            let c = self.in_payload(link_c, pose_c);
            let axis = a.rotation * Vector3::z();
            springs.push(CoilSpring {
                body_point: c.translation.vector.into(),
                axis: axis.into(),
                axial_n_per_m: k[2],
                lateral_n_per_m: k[0],
                preload_compression_m: (a.translation.vector - c.translation.vector).dot(&axis),
            });
        }
        Ok(springs)
    }

    /// The dampers: each `mrsim:mr_damper`, in document order.
    fn read_dampers(&self) -> Result<Vec<DamperSpec>, SuspensionError> {
        let balls: Vec<_> = elements(self.root, DRAKE, "ball_constraint").collect();
        let mut dampers = Vec::new();
        for m in elements(self.root, MRSIM, "mr_damper") {
            dampers.push(self.read_damper(m, &balls)?);
        }
        Ok(dampers)
    }

    /// One damper `m`: its stroke joint, its leg's floor attachment, the ball constraint that
    /// closes the leg at the payload (among `balls`) and its two moving links.
    fn read_damper(
        &self,
        m: roxmltree::Node<'a, 'i>,
        balls: &[roxmltree::Node<'a, 'i>],
    ) -> Result<DamperSpec, SuspensionError> {
        let r = &self.r;
        let name = r.attr(m, "name")?.to_string();
        let stroke = r.attr(m, "stroke_joint")?;
        let j = self.stroke_joint(m, stroke)?;
        let rod = j.child.link.as_str();
        let floor_pt = self.floor_point(m, j)?;
        self.check_stroke_axis(m, stroke, j, rod, floor_pt)?;
        let p_bq = self.ball_point(m, rod, balls)?;
        // The leg's moving links: the rod (child of the stroke joint) and the cylinder (its
        // parent), whose frames' z axes are the stroke axis; the cross of the universal
        // joint sits at the floor pivot and is lumped into the cylinder.
        let cylinder_name = j.parent.link.as_str();
        let crosses: Vec<&str> = self.crosses(cylinder_name);
        let cylinder = self.leg_link(m, cylinder_name, &crosses)?;
        let rod_link = self.leg_link(m, rod, &[])?;
        let q_star_m: f64 = r
            .attr(m, "q_star_m")?
            .parse()
            .map_err(|_| r.err(describe(m), "`q_star_m` must be a number"))?;
        Ok(DamperSpec {
            name,
            dataset: r.attr(m, "dataset")?.to_string(),
            q_star_m,
            body_point: p_bq.into(),
            floor_point: floor_pt.into(),
            cylinder,
            rod: rod_link,
        })
    }

    /// The joint named `stroke` by damper `m`, which must be prismatic.
    fn stroke_joint(
        &self,
        m: roxmltree::Node<'a, 'i>,
        stroke: &str,
    ) -> Result<&'a urdf_rs::Joint, SuspensionError> {
        let r = &self.r;
        let j = self.joints.get(stroke).ok_or_else(|| {
            r.err(describe(m), format!("`stroke_joint` names the unknown joint `{stroke}`"))
        })?;
        if !matches!(j.joint_type, urdf_rs::JointType::Prismatic) {
            return Err(r.err(describe(m), format!("stroke joint `{stroke}` must be prismatic")));
        }
        Ok(*j)
    }

    /// The floor attachment D_i of damper `m`'s leg above stroke joint `j`, in the payload frame.
    fn floor_point(
        &self,
        m: roxmltree::Node<'a, 'i>,
        j: &urdf_rs::Joint,
    ) -> Result<Vector3<f64>, SuspensionError> {
        let r = &self.r;
        let floor = self.floor;
        // Walk down to the joint that leaves the floor: its origin is D_i.
        let mut chain = j;
        while chain.parent.link != floor {
            chain = self
                .parent_joint
                .get(chain.parent.link.as_str())
                .ok_or_else(|| r.err(describe(m), "the leg does not reach the floor"))?;
        }
        Ok(self.in_payload(floor, pose(chain.origin.xyz.0, chain.origin.rpy.0)).translation.vector)
    }

    /// Checks that the axis of damper `m`'s stroke joint `j` (named `stroke`) points from the
    /// floor attachment `floor_pt` to the origin of the rod link `rod`.
    fn check_stroke_axis(
        &self,
        m: roxmltree::Node<'a, 'i>,
        stroke: &str,
        j: &urdf_rs::Joint,
        rod: &str,
        floor_pt: Vector3<f64>,
    ) -> Result<(), SuspensionError> {
        let r = &self.r;
        let rod_pt = self.in_payload(rod, Isometry3::identity()).translation.vector;
        let stroke_axis = (self.payload_pose.inverse()
            * self.global[j.parent.link.as_str()]
            * pose(j.origin.xyz.0, j.origin.rpy.0))
        .rotation
            * Vector3::from(j.axis.xyz.0);
        let span = rod_pt - floor_pt;
        if span.norm() <= 0.0 || stroke_axis.normalize().dot(&span.normalize()) < 1.0 - 1e-9 {
            return Err(r.err(describe(m), format!("the stroke axis of `{stroke}` must point from the floor attachment to the rod end")));
        }
        Ok(())
    }

    /// The payload point `ball_constraint_p_BQ` of the `drake:ball_constraint` (among `balls`)
    /// that joins damper `m`'s rod link `rod` to the payload, which must be closed at
    /// equilibrium.
    fn ball_point(
        &self,
        m: roxmltree::Node<'a, 'i>,
        rod: &str,
        balls: &[roxmltree::Node<'a, 'i>],
    ) -> Result<Vector3<f64>, SuspensionError> {
        let r = &self.r;
        let payload_name = self.payload_name;
        let ball = balls
            .iter()
            .find(|b| {
                let body = |t: &str| r.child(**b, DRAKE, t).ok().and_then(|c| c.attribute("name"));
                body("ball_constraint_body_A") == Some(rod)
                    && body("ball_constraint_body_B") == Some(payload_name)
            })
            .ok_or_else(|| {
                r.err(
                    describe(m),
                    format!("no drake:ball_constraint joins rod link `{rod}` to `{payload_name}`"),
                )
            })?;
        let p_bq = Vector3::from(r.vec3_attr(
            r.child(*ball, DRAKE, "ball_constraint_p_BQ")?,
            "value",
            None,
        )?);
        let p_ap = Vector3::from(r.vec3_attr(
            r.child(*ball, DRAKE, "ball_constraint_p_AP")?,
            "value",
            None,
        )?);
        let rod_end = self.in_payload(rod, pose(p_ap.into(), [0.0; 3])).translation.vector;
        if (rod_end - p_bq).norm() > 1e-6 {
            return Err(r.err(describe(*ball), format!("the ball constraint is open at equilibrium: rod end {rod_end:?} vs payload point {p_bq:?} (m)")));
        }
        Ok(p_bq)
    }

    /// The links between the floor pivot and the cylinder link `cylinder_name` (the universal
    /// joint's cross), to be lumped into the cylinder.
    fn crosses(&self, cylinder_name: &'a str) -> Vec<&'a str> {
        let mut v = Vec::new();
        let mut l = cylinder_name;
        while let Some(pj) = self.parent_joint.get(l) {
            if pj.parent.link == self.floor {
                break;
            }
            v.push(pj.parent.link.as_str());
            l = pj.parent.link.as_str();
        }
        v
    }

    /// A moving link `name` of damper `m`'s leg, axisymmetric about its frame's z axis (the
    /// stroke axis), with the masses of the links `lumped` added.
    fn leg_link(
        &self,
        m: roxmltree::Node<'a, 'i>,
        name: &str,
        lumped: &[&'a str],
    ) -> Result<LegLink, SuspensionError> {
        let r = &self.r;
        let links = &self.links;
        let element = format!("<link name=\"{name}\">");
        let link = links
            .get(name)
            .ok_or_else(|| r.err(describe(m), format!("names the unknown link `{name}`")))?;
        let i = &link.inertial;
        let extra: f64 =
            lumped.iter().filter_map(|l| links.get(l)).map(|l| l.inertial.mass.value).sum();
        let mass = i.mass.value + extra;
        if !mass.is_finite() || i.mass.value <= 0.0 {
            return Err(r.err(
                element,
                format!("a damper leg link needs a positive mass, got {}", i.mass.value),
            ));
        }
        let com = Vector3::from(i.origin.xyz.0);
        if com.x.abs() > 1e-9 || com.y.abs() > 1e-9 {
            return Err(r.err(element, "a damper leg link's centre of mass must lie on the damper axis (its frame's z axis)"));
        }
        let iz = &i.inertia;
        if iz.ixx < 0.0 || iz.izz < 0.0 || (iz.ixx - iz.iyy).abs() > 1e-9 * iz.ixx.max(1e-12) {
            return Err(
                r.err(element, "a damper leg link must be axisymmetric (ixx = iyy ≥ 0, izz ≥ 0)")
            );
        }
        Ok(LegLink {
            mass_kg: mass,
            com_m: com.z * i.mass.value / mass,
            inertia_kg_m2: [iz.ixx, iz.izz],
        })
    }

    /// The accelerometers: each `mrsim:accelerometer`'s name and position in the payload frame.
    fn read_accelerometers(&self) -> Result<Vec<(String, Point3<f64>)>, SuspensionError> {
        let r = &self.r;
        let mut accelerometers: Vec<(String, Point3<f64>)> = Vec::new();
        for a in elements(self.root, MRSIM, "accelerometer") {
            let link = r.attr(a, "link")?;
            if !self.links.contains_key(link) {
                return Err(r.err(describe(a), format!("names the unknown link `{link}`")));
            }
            let p = self.in_payload(link, pose(r.vec3_attr(a, "xyz", Some([0.0; 3]))?, [0.0; 3]));
            accelerometers
                .push((r.attr(a, "name")?.to_string(), Point3::from(p.translation.vector)));
        }
        Ok(accelerometers)
    }
}

impl SuspensionSpec {
    /// Reads a suspension from URDF text; `file` names it in errors. The URDF must be written at
    /// static equilibrium: the payload on a floating joint from the floor (the root), each damper
    /// leg a chain from the floor closed at the payload by a `drake:ball_constraint`, each coil
    /// spring a `drake:linear_bushing_rpy` between a floor frame at the spring's free end and a
    /// payload frame at its seat. The dampers' data sets are read by
    /// [`SuspensionSpec::resolve`].
    pub fn from_urdf(file: &str, text: &str) -> Result<Self, SuspensionError> {
        let robot = urdf_rs::read_from_string(text).map_err(|e| SuspensionError::Syntax {
            file: file.into(),
            message: format!("not valid URDF: {e}"),
        })?;
        let doc = roxmltree::Document::parse(text).map_err(|e| SuspensionError::Syntax {
            file: file.into(),
            message: format!("not well-formed XML: {e}"),
        })?;
        let tree = Tree::new(Reader { file }, &robot, doc.root_element())?;
        let (payload, payload_size_m, payload_box_center_m) = tree.read_payload()?;

        // Extension elements.
        let frames = tree.read_frames()?;
        let springs = tree.read_springs(&frames)?;
        let dampers = tree.read_dampers()?;
        if springs.is_empty() && dampers.is_empty() {
            return Err(tree.r.err(
                "<robot>",
                "has no coil springs (drake:linear_bushing_rpy) and no dampers (mrsim:mr_damper)",
            ));
        }
        let accelerometers = tree.read_accelerometers()?;
        Ok(Suspension {
            name: robot.name.clone(),
            payload_size_m,
            payload_box_center_m,
            accelerometers,
            payload,
            springs,
            dampers,
        })
    }
}

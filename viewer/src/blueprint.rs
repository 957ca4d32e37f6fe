//! The recordings' blueprints, written as the blueprint archetypes themselves. The SDK's builder
//! (`re_sdk::blueprint`) cannot set a 3D view's camera (`EyeControls3D` is a view property it
//! keeps private for 3D views), so the layout is logged here: containers, views, the eye of
//! each 3D view, the time panel. Ids are name-based UUIDs, so a recording's blueprint is the
//! same from run to run.

use re_sdk::external::re_log_types::BlueprintActivationCommand;
use re_sdk::log::LogMsg;
use re_sdk::{RecordingStream, RecordingStreamBuilder, RecordingStreamResult};
use re_sdk_types::blueprint::archetypes::{
    ContainerBlueprint, EyeControls3D, PanelBlueprint, TimePanelBlueprint, ViewBlueprint,
    ViewContents, ViewportBlueprint,
};
use re_sdk_types::blueprint::components::{
    AutoLayout, AutoViews, ColumnShare, ContainerKind, Eye3DKind, Fps, GridColumns,
    IncludedContent, LoopMode, PanelState, PlayState, QueryExpression, RootContainer, RowShare,
    TimelineName, ViewClass,
};
use re_sdk_types::components::Name;
use re_sdk_types::datatypes::{Bool, Float32, Float64, UInt32};

/// A 3D view's camera: where the eye is, what it looks at, which way is up (world axes [m]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Eye {
    /// Eye position.
    pub position: [f32; 3],
    /// The point looked at (the orbit centre).
    pub look_target: [f32; 3],
    /// The up direction.
    pub up: [f32; 3],
}

impl Eye {
    /// An eye that frames a box of `size` centred at `center` (world, Z up): from the front-right,
    /// slightly above, far enough that the box's bounding sphere fills most of a 50° field of
    /// view.
    pub fn framing(center: [f64; 3], size: [f64; 3]) -> Self {
        let radius = 0.5 * (size[0] * size[0] + size[1] * size[1] + size[2] * size[2]).sqrt();
        let distance = 1.15 * radius / (25f64.to_radians()).sin();
        // Direction from the target to the eye: azimuth 35° off the x axis, 20° up.
        let (az, el) = (35f64.to_radians(), 20f64.to_radians());
        let dir = [el.cos() * az.cos(), -el.cos() * az.sin(), el.sin()];
        let position: [f64; 3] = std::array::from_fn(|k| center[k] + distance * dir[k]);
        Self {
            position: position.map(|x| x as f32),
            look_target: center.map(|x| x as f32),
            up: [0.0, 0.0, 1.0],
        }
    }
}

/// A view of the layout.
#[derive(Debug, Clone)]
pub(crate) struct View {
    /// The view class: "3D", "2D", "TimeSeries", "TextDocument", "TextLog".
    pub class: &'static str,
    /// The title.
    pub name: String,
    /// The entity the view shows, with its children.
    pub origin: String,
    /// The camera of a 3D view.
    pub eye: Option<Eye>,
}

impl View {
    /// A view of `class` titled `name` showing `origin` and below.
    pub fn new(class: &'static str, name: impl Into<String>, origin: impl Into<String>) -> Self {
        Self { class, name: name.into(), origin: origin.into(), eye: None }
    }

    /// The same view seen by `eye`.
    pub fn with_eye(mut self, eye: Eye) -> Self {
        self.eye = Some(eye);
        self
    }
}

/// A node of the layout tree.
#[derive(Debug, Clone)]
pub(crate) enum Node {
    /// A view.
    View(View),
    /// A container of nodes.
    Container {
        /// Horizontal, vertical, grid or tabs.
        kind: ContainerKind,
        /// The children, in order.
        children: Vec<Node>,
        /// Relative widths of the columns (horizontal containers).
        column_shares: Option<Vec<f32>>,
        /// Relative heights of the rows (vertical containers).
        row_shares: Option<Vec<f32>>,
        /// Columns of a grid.
        grid_columns: Option<u32>,
    },
}

impl Node {
    /// A container of `kind` holding `children`.
    pub fn container(kind: ContainerKind, children: Vec<Node>) -> Self {
        Self::Container {
            kind,
            children,
            column_shares: None,
            row_shares: None,
            grid_columns: None,
        }
    }
}

/// What the time panel starts on.
#[derive(Debug, Clone, Copy)]
pub(crate) struct TimePanel {
    /// The timeline selected.
    pub timeline: &'static str,
    /// Play from the start, looping over the whole timeline (the mode animations).
    pub looping: bool,
    /// Frames per second of a sequence timeline, if not the viewer's default.
    pub fps: Option<f64>,
}

/// The layout: a tree of containers and views, and the time panel.
#[derive(Debug, Clone)]
pub(crate) struct Layout {
    /// The root container.
    pub root: Node,
    /// The time panel.
    pub time_panel: TimePanel,
}

/// A name-based id, so that the same layout gets the same ids.
fn id(path: &str) -> uuid::Uuid {
    uuid::Uuid::new_v5(&uuid::Uuid::NAMESPACE_OID, format!("mrsim blueprint {path}").as_bytes())
}

/// Logs `node` (at position `path` of the tree) and its children; returns its blueprint path.
fn log_node(stream: &RecordingStream, node: &Node, path: &str) -> RecordingStreamResult<String> {
    match node {
        Node::View(v) => {
            let at = format!("view/{}", id(path));
            let contents = ViewContents::new([QueryExpression("$origin/**".into())]);
            stream.log(format!("{at}/ViewContents"), &contents)?;
            let view = ViewBlueprint::new(ViewClass(v.class.into()))
                .with_display_name(Name(v.name.clone().into()))
                .with_space_origin(v.origin.clone());
            stream.log(at.clone(), &view)?;
            if let Some(eye) = v.eye {
                let controls = EyeControls3D::new()
                    .with_kind(Eye3DKind::Orbital)
                    .with_position(eye.position)
                    .with_look_target(eye.look_target)
                    .with_eye_up(eye.up);
                stream.log(format!("{at}/EyeControls3D"), &controls)?;
            }
            Ok(at)
        }
        Node::Container { kind, children, column_shares, row_shares, grid_columns } => {
            let at = format!("container/{}", id(path));
            let mut contents = Vec::with_capacity(children.len());
            for (i, child) in children.iter().enumerate() {
                let child_at = log_node(stream, child, &format!("{path}/{i}"))?;
                contents.push(IncludedContent(child_at.into()));
            }
            let mut arch = ContainerBlueprint::new(*kind).with_contents(contents);
            if let Some(shares) = column_shares {
                arch = arch.with_col_shares(shares.iter().map(|&s| ColumnShare(Float32(s))));
            }
            if let Some(shares) = row_shares {
                arch = arch.with_row_shares(shares.iter().map(|&s| RowShare(Float32(s))));
            }
            if let Some(n) = grid_columns {
                arch = arch.with_grid_columns(GridColumns(UInt32(*n)));
            }
            stream.log(at.clone(), &arch)?;
            Ok(at)
        }
    }
}

/// The layout as the log messages of a blueprint store of application `app`.
fn messages(app: &'static str, layout: &Layout) -> RecordingStreamResult<Vec<LogMsg>> {
    let (stream, storage) = RecordingStreamBuilder::new(app)
        .recording_id(id(&format!("{app} store")).to_string())
        .blueprint()
        .memory()?;
    // The viewer identifies blueprint data by this timeline.
    stream.set_time_sequence("blueprint", 0);
    // The root is a container (a lone view is put in one), logged at path "root".
    let root = match &layout.root {
        Node::View(_) => Node::container(ContainerKind::Tabs, vec![layout.root.clone()]),
        container => container.clone(),
    };
    log_node(&stream, &root, "root")?;
    let viewport = ViewportBlueprint::new()
        .with_root_container(RootContainer(id("root").into()))
        .with_auto_layout(AutoLayout(Bool(false)))
        .with_auto_views(AutoViews(Bool(false)));
    stream.log("viewport", &viewport)?;
    let mut panel =
        TimePanelBlueprint::new().with_timeline(TimelineName(layout.time_panel.timeline.into()));
    if layout.time_panel.looping {
        panel = panel.with_play_state(PlayState::Playing).with_loop_mode(LoopMode::All);
    }
    if let Some(fps) = layout.time_panel.fps {
        panel = panel.with_fps(Fps(Float64(fps)));
    }
    stream.log("time_panel", &panel)?;
    // The recording's views get the window: the blueprint and selection panels start folded.
    let folded = PanelBlueprint::new().with_state(PanelState::Collapsed);
    stream.log("blueprint_panel", &folded)?;
    stream.log("selection_panel", &folded)?;
    Ok(storage.take())
}

/// Sends `layout` to `rec` as its active and default blueprint.
pub(crate) fn send(
    rec: &RecordingStream,
    app: &'static str,
    layout: &Layout,
) -> RecordingStreamResult<()> {
    let msgs = messages(app, layout)?;
    let Some(LogMsg::SetStoreInfo(info)) = msgs.first() else {
        unreachable!("a blueprint stream starts with its store info");
    };
    let blueprint_id = info.info.store_id.clone();
    let activation =
        BlueprintActivationCommand { blueprint_id, make_active: true, make_default: true };
    rec.send_blueprint(msgs, activation);
    Ok(())
}

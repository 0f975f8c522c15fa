//! Side-view pictures of a step negotiation (issue 18): a filmstrip PNG with one panel at each
//! mode change and at the end of each gait move, and an animated GIF of the whole run.
//!
//! [`Film`] takes the messages a run puts on its topics (`joint_states` and `odom` paired by
//! stamp, `locomotion_mode`, `gait_status`, `step_description`), live in `cricket negotiate` or
//! from a bag in `cricket bag render`, so both draw the same pictures. The robot is drawn from
//! the URDF's collision shapes placed by forward kinematics (`RobotModel::link_poses`), each
//! shape's side view the convex hull of its projected outline, and each leg as the line through
//! its joint frames; the step is its box. The view looks along +y (x right, z up), so the right
//! legs (y < 0) are the near ones, drawn last and darker.

use std::collections::{BTreeMap, HashMap};
use std::path::Path;

use cricket_msgs::cricket::{GaitStatus, LocomotionMode, NegotiationEvent as EventMsg, StepDescription};
use cricket_msgs::geometry_msgs::TransformStamped;
use cricket_msgs::nav_msgs::Odometry;
use cricket_msgs::sensor_msgs::JointState;
use cricket_msgs::tf2_msgs::TFMessage;
use locomotion::model::{ModelError, RobotModel, Shape};
use locomotion::stability::SupportPolygon;
use nalgebra::{Isometry3, Point3};
use plotters::coord::Shift;
use plotters::prelude::*;

use super::{FONT, PlotError, err, prepare};
use locomotion::negotiation::NegotiationEvent;

use crate::ros::codes::{WireCode, gait_name, mode_name};
use crate::ros::robot_state::{Throttle, checked_isometry};
use locomotion::kinematics::frames::JointFrames;

/// The choices of `params/film.yaml`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Deserialize)]
pub struct FilmOptions {
    pub pose_frequency_hz: f64,
    pub columns: usize,
    pub filmstrip_px_per_m: f64,
    pub gif_frame_period_s: f64,
    pub gif_frame_delay_ms: u32,
    pub gif_px_per_m: f64,
}

impl FilmOptions {
    /// `params/film.yaml`, checked.
    pub fn load_default() -> Result<Self, String> {
        let set = locomotion::params::load_default("film.yaml", "/cricket_film").map_err(|e| e.to_string())?;
        let o: FilmOptions = set.section("film").map_err(|e| format!("params/film.yaml: {e}"))?;
        let ok = |v: f64| v.is_finite() && v > 0.0;
        if o.columns == 0
            || !ok(o.pose_frequency_hz)
            || !ok(o.filmstrip_px_per_m)
            || !ok(o.gif_frame_period_s)
            || !ok(o.gif_px_per_m)
            || o.gif_frame_delay_ms == 0
        {
            return Err(format!("params/film.yaml: every film.* must be positive: {o:?}"));
        }
        Ok(o)
    }
}

/// The robot at one instant: every link's pose in the world (`odom`), in model link order.
#[derive(Debug, Clone, PartialEq)]
pub struct Pose {
    pub t_s: f64,
    pub links: Vec<Isometry3<f64>>,
}

impl Pose {
    /// By forward kinematics of joint values in the model's movable order [rad] with the root
    /// at `root`.
    pub fn from_joints(model: &RobotModel, t_s: f64, q: &[f64], root: &Isometry3<f64>) -> Result<Pose, ModelError> {
        Ok(Pose { t_s, links: model.link_poses(q, root)? })
    }

    /// The root link's pose.
    pub fn root<'a>(&'a self, model: &RobotModel) -> &'a Isometry3<f64> {
        &self.links[model.root_index()]
    }
}

/// What a panel marks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MarkKind {
    /// A gait move ends.
    MoveEnd,
    /// The sim saw a milestone.
    Event(NegotiationEvent),
    /// The transition node changed the mode (its `LocomotionMode` codes).
    Mode { mode: u8, gait: u8 },
}

impl MarkKind {
    /// Order among marks of the same instant, by cause: a move ends, the sim sees a milestone,
    /// then the transition node changes the mode. Live, the three topics arrive in any order;
    /// sorted so, a bag and a live run give the same panels.
    fn rank(self) -> u8 {
        match self {
            MarkKind::MoveEnd => 0,
            MarkKind::Event(_) => 1,
            MarkKind::Mode { .. } => 2,
        }
    }
    /// The run is over here: on top of the step, or stopped.
    fn ends_run(self) -> bool {
        matches!(self, MarkKind::Event(NegotiationEvent::Finished))
            || matches!(self, MarkKind::Mode { mode, .. } if mode == LocomotionMode::STOPPED)
    }
}

/// A panel's instant and what happened there.
#[derive(Debug, Clone, PartialEq)]
pub struct Mark {
    pub t_s: f64,
    pub label: String,
    pub kind: Option<MarkKind>,
}

/// A run's poses and marks, collected from its messages. Poses are kept at most
/// `film.pose_frequency_hz` on sim time (the first of each interval, as the sim thins /tf),
/// from `/tf` or from joint states with odometry, whichever the run gives.
#[derive(Debug, Clone)]
pub struct Film {
    model: RobotModel,
    keep: Throttle,
    /// The frame tree of the joint-state name order last seen (None: that order does not name
    /// every movable joint of the model once).
    frames: Option<(Vec<String>, Option<JointFrames>)>,
    /// Halves of a pose by stamp [ns] until both the joint state (as joint edges) and the
    /// odometry (root pose) are in; at most `PENDING` stamps are kept.
    pending: BTreeMap<i64, (Option<Vec<Isometry3<f64>>>, Option<Isometry3<f64>>)>,
    poses: Vec<Pose>,
    marks: Vec<Mark>,
    step: Option<StepDescription>,
    mode: Option<(u8, u8)>,
    gait_move: String,
}

/// Stamps of unpaired joint states or odometry kept (1 s at the sim's 100 Hz).
const PENDING: usize = 100;

fn ns(t: &cricket_msgs::builtin_interfaces::Time) -> i64 {
    t.as_nanos()
}

impl Film {
    /// A film of `model`'s poses, at most `pose_frequency_hz` (> 0) of them a second.
    pub fn new(model: RobotModel, pose_frequency_hz: f64) -> Result<Self, String> {
        Ok(Film {
            model,
            keep: Throttle::new(pose_frequency_hz).map_err(|e| format!("film.pose_frequency_hz: {e}"))?,
            frames: None,
            pending: BTreeMap::new(),
            poses: vec![],
            marks: vec![],
            step: None,
            mode: None,
            gait_move: String::new(),
        })
    }

    pub fn poses(&self) -> &[Pose] {
        &self.poses
    }
    pub fn marks(&self) -> &[Mark] {
        &self.marks
    }

    fn complete(&mut self, stamp: i64) {
        if let Some((Some(_), Some(_))) = self.pending.get(&stamp)
            && let Some((Some(edges), Some(root))) = self.pending.remove(&stamp)
        {
            let t = stamp as f64 * 1e-9;
            if self.later(t)
                && self.keep.due(t)
                && let Some(links) = self.model.compose(&root, |j| edges.get(j).copied())
            {
                self.poses.push(Pose { t_s: t, links });
            }
            // Halves older than a complete pose will never pair (the sim publishes both).
            self.pending.retain(|&t, _| t > stamp);
        }
        // A run with joint states but no odometry (or the reverse) pairs nothing: keep a bound.
        while self.pending.len() > PENDING {
            self.pending.pop_first();
        }
    }

    /// Only poses after the last one are taken (a late duplicate is dropped).
    fn later(&self, t: f64) -> bool {
        self.poses.last().is_none_or(|p| t > p.t_s)
    }

    /// A /tf message with the whole tree of one instant (as the sim publishes it): every
    /// link's pose composed from the root's edge down. A message that lacks an edge of the
    /// model's tree, or whose edges are not of one stamp, is not a pose.
    pub fn tf(&mut self, m: &TFMessage) {
        let Some(first) = m.transforms.first() else { return };
        let stamp = &first.header.stamp;
        let t = stamp.as_secs();
        if m.transforms.iter().any(|e| e.header.stamp != *stamp) || !self.later(t) {
            return;
        }
        let edge: HashMap<&str, &TransformStamped> = m.transforms.iter().map(|e| (e.child_frame_id.as_str(), e)).collect();
        let model = &self.model;
        let iso = |e: &TransformStamped| {
            let (p, q) = (&e.transform.translation, &e.transform.rotation);
            checked_isometry([p.x, p.y, p.z], [q.x, q.y, q.z, q.w])
        };
        let Some(root) = edge.get(model.root().name.as_str()).and_then(|e| iso(e)) else { return };
        let joint_edge = |j: usize| {
            let joint = &model.joints()[j];
            let e = edge.get(model.links()[joint.child].name.as_str())?;
            (e.header.frame_id == model.links()[joint.parent].name).then(|| iso(e)).flatten()
        };
        if let Some(links) = model.compose(&root, joint_edge)
            && self.keep.due(t)
        {
            self.poses.push(Pose { t_s: t, links });
        }
    }

    /// A joint state: a pose with the odometry of its stamp. One that does not name every
    /// movable joint of the model once, or names one it lacks, or has a value that is not
    /// finite, is none.
    pub fn joint_states(&mut self, m: &JointState) {
        if m.position.len() != m.name.len() {
            return;
        }
        if self.frames.as_ref().is_none_or(|(names, _)| *names != m.name) {
            self.frames = Some((m.name.clone(), JointFrames::new(&self.model, &m.name).ok()));
        }
        let Some((_, Some(frames))) = &mut self.frames else { return };
        let Ok(edges) = frames.compute(&self.model, &m.position) else { return };
        let edges = edges.to_vec();
        let t = ns(&m.header.stamp);
        self.pending.entry(t).or_default().0 = Some(edges);
        self.complete(t);
    }

    pub fn odom(&mut self, m: &Odometry) {
        let (p, o) = (&m.pose.pose.position, &m.pose.pose.orientation);
        let Some(root) = checked_isometry([p.x, p.y, p.z], [o.x, o.y, o.z, o.w]) else { return };
        let t = ns(&m.header.stamp);
        self.pending.entry(t).or_default().1 = Some(root);
        self.complete(t);
    }

    pub fn step(&mut self, m: &StepDescription) {
        self.step = Some(m.clone());
    }

    /// A mode message: a panel when the mode or its gait changes.
    pub fn mode(&mut self, m: &LocomotionMode) {
        if self.mode == Some((m.mode, m.gait)) {
            return;
        }
        self.mode = Some((m.mode, m.gait));
        let gait = gait_name(m.gait);
        let label = if gait == "none" { mode_name(m.mode).to_string() } else { format!("{} ({gait})", mode_name(m.mode)) };
        self.marks.push(Mark { t_s: m.header.stamp.as_secs(), label, kind: Some(MarkKind::Mode { mode: m.mode, gait: m.gait }) });
    }

    /// A negotiation event (front or rear tracks reach the step, the robot is on top).
    pub fn event(&mut self, m: &EventMsg) {
        let Some(event) = NegotiationEvent::from_code(m.event) else { return };
        let label = match event {
            NegotiationEvent::FrontReached => "front tracks reach the step",
            NegotiationEvent::RearReached => "rear tracks reach the step",
            NegotiationEvent::Finished => "on top of the step",
            NegotiationEvent::Reset => return,
        };
        self.marks.push(Mark { t_s: m.header.stamp.as_secs(), label: label.into(), kind: Some(MarkKind::Event(event)) });
    }

    /// A gait status: a panel where a move ends (the next begins, or the gait is over).
    pub fn gait_status(&mut self, m: &GaitStatus) {
        let over = m.state == GaitStatus::STATE_DONE || m.state == GaitStatus::STATE_FAILED;
        if !self.gait_move.is_empty() && (m.r#move != self.gait_move || over) {
            let label = format!("end of: {}", self.gait_move);
            self.marks.push(Mark { t_s: m.header.stamp.as_secs(), label, kind: Some(MarkKind::MoveEnd) });
        }
        self.gait_move = if over { String::new() } else { m.r#move.clone() };
    }

    /// The pose at or just after `t_s` (the last one for a later time), if any.
    pub fn pose_at(&self, t_s: f64) -> Option<&Pose> {
        let k = self.poses.partition_point(|p| p.t_s < t_s - 1e-9);
        self.poses.get(k).or(self.poses.last())
    }

    /// The marks in time order (by cause within an instant).
    fn sorted_marks(&self) -> Vec<Mark> {
        let rank = |m: &Mark| m.kind.map_or(u8::MAX, MarkKind::rank);
        let mut marks = self.marks.clone();
        marks.sort_by(|a, b| a.t_s.total_cmp(&b.t_s).then(rank(a).cmp(&rank(b))));
        marks
    }

    /// The panels: every mark in time order with its pose; a film that never saw the run end
    /// (on top, or stopped; e.g. a bag cut short) ends with its last pose ("end").
    pub fn panels(&self) -> Vec<(Mark, &Pose)> {
        let marks = self.sorted_marks();
        let ended = marks.iter().any(|m| m.kind.is_some_and(MarkKind::ends_run));
        let mut out: Vec<(Mark, &Pose)> = marks
            .into_iter()
            .filter_map(|m| {
                let p = self.pose_at(m.t_s)?;
                Some((m, p))
            })
            .collect();
        if let Some(last) = self.poses.last().filter(|_| !ended) {
            out.push((Mark { t_s: last.t_s, label: "end".into(), kind: None }, last));
        }
        out
    }
}

/// What one pose looks like from the side: polygons (x, z) [m] with a colour class.
#[derive(Debug, Clone, PartialEq)]
pub struct Outline {
    /// (near side: right legs and the body's near face; polygon).
    pub shapes: Vec<(Side, Vec<(f64, f64)>)>,
    /// Each leg's line through its link frames, base to sprocket.
    pub legs: Vec<(Side, Vec<(f64, f64)>)>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    Far,
    Body,
    Near,
}

/// The side-view outline of projected points: their convex hull, counter-clockwise (the
/// support-polygon hull of `locomotion::stability`, here on the x-z plane); empty when a point
/// is not finite.
pub fn convex_hull(p: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    let pts: Vec<nalgebra::Point2<f64>> = p.iter().map(|&(x, z)| nalgebra::Point2::new(x, z)).collect();
    SupportPolygon::from_ground_points(&pts).map_or(vec![], |h| h.vertices().iter().map(|v| (v.x, v.y)).collect())
}

/// Points of a shape's surface outline in its own frame, enough for its side-view hull.
fn shape_points(shape: &Shape) -> Vec<Point3<f64>> {
    const N: usize = 24;
    let ring = |r: f64, z: f64| {
        (0..N).map(move |k| {
            let a = std::f64::consts::TAU * k as f64 / N as f64;
            Point3::new(r * a.cos(), r * a.sin(), z)
        })
    };
    match *shape {
        Shape::Box { size: [x, y, z] } => {
            let mut v = vec![];
            for sx in [-0.5, 0.5] {
                for sy in [-0.5, 0.5] {
                    for sz in [-0.5, 0.5] {
                        v.push(Point3::new(sx * x, sy * y, sz * z));
                    }
                }
            }
            v
        }
        Shape::Cylinder { radius, length } => ring(radius, -0.5 * length).chain(ring(radius, 0.5 * length)).collect(),
        // A sphere's outline from any side is a great circle: three orthogonal ones cover it.
        Shape::Sphere { radius } | Shape::Capsule { radius, length: _ } => {
            let half = if let Shape::Capsule { length, .. } = *shape { 0.5 * length } else { 0.0 };
            let mut v = vec![];
            for c in [-half, half] {
                for p in ring(radius, 0.0) {
                    v.push(Point3::new(p.x, p.y, c));
                    v.push(Point3::new(p.x, 0.0, c + p.y));
                    v.push(Point3::new(0.0, p.x, c + p.y));
                }
            }
            v
        }
        Shape::Mesh => vec![],
    }
}

/// The side view of the robot at `pose`.
pub fn outline(model: &RobotModel, pose: &Pose) -> Result<Outline, ModelError> {
    let poses = &pose.links;
    if poses.len() != model.links().len() {
        return Err(ModelError::InvalidJoint {
            joint: "(all)".into(),
            why: format!("{} link poses for {} links", poses.len(), model.links().len()),
        });
    }
    let root_y = pose.root(model).translation.vector.y;
    let side_of = |y: f64, root: bool| {
        if root {
            Side::Body
        } else if y > root_y {
            Side::Far
        } else {
            Side::Near
        }
    };
    let mut shapes = vec![];
    for (l, (link, p)) in model.links().iter().zip(poses).enumerate() {
        let is_root = l == model.root_index();
        for c in &link.collisions {
            let world = p * c.origin;
            let pts: Vec<Point3<f64>> = shape_points(&c.shape).iter().map(|q| world * q).collect();
            if pts.is_empty() {
                continue;
            }
            let y = pts.iter().map(|q| q.y).sum::<f64>() / pts.len() as f64;
            shapes.push((side_of(y, is_root), convex_hull(pts.iter().map(|q| (q.x, q.z)).collect())));
        }
    }
    // Each leg: from its first link below the root down the first-child line to its end.
    let mut legs = vec![];
    for &j0 in &model.root().child_joints {
        let mut line = vec![];
        let mut j = Some(j0);
        let mut y = 0.0;
        while let Some(jj) = j {
            let child = model.joints()[jj].child;
            let o = poses[child].translation.vector;
            line.push((o.x, o.z));
            y = o.y;
            j = model.links()[child].child_joints.first().copied();
        }
        legs.push((side_of(y, false), line));
    }
    Ok(Outline { shapes, legs })
}

/// Panel geometry shared by the filmstrip and the GIF: a window of `width_m` × `height_m`
/// around the robot, in pixels of `px_per_m`.
#[derive(Debug, Clone, Copy)]
struct View {
    width_m: f64,
    z0: f64,
    z1: f64,
    px_per_m: f64,
    label_px: i32,
}

impl View {
    fn size(&self) -> (u32, u32) {
        ((self.width_m * self.px_per_m).round() as u32, ((self.z1 - self.z0) * self.px_per_m).round() as u32 + self.label_px as u32)
    }
}

/// The window that holds the robot in every outline and the step top; an error in one line
/// when that is too big to draw.
fn view_for(outlines: &[Outline], step: Option<&StepDescription>, px_per_m: f64, label_px: i32) -> Result<View, String> {
    let (mut w, mut z0, mut z1) = (0.0f64, 0.0f64, step.map_or(0.0, |s| s.height_m));
    for o in outlines {
        let (mut a, mut b) = (f64::INFINITY, f64::NEG_INFINITY);
        for &(x, z) in o.shapes.iter().flat_map(|(_, s)| s.iter()) {
            a = a.min(x);
            b = b.max(x);
            z0 = z0.min(z);
            z1 = z1.max(z);
        }
        w = w.max(b - a);
    }
    let v = View { width_m: w + 0.5, z0: z0 - 0.03, z1: z1 + 0.05, px_per_m, label_px };
    // A pose or step far out (a sim that blew up, a corrupt bag) must not ask for a canvas of
    // gigapixels.
    let (pw, ph) = ((v.width_m * px_per_m).ceil(), ((v.z1 - v.z0) * px_per_m).ceil());
    if !(pw.is_finite() && ph.is_finite()) || pw > MAX_PANEL_PX || ph > MAX_PANEL_PX {
        return Err(format!(
            "the robot and step span {:.1} m x {:.1} m, beyond a {MAX_PANEL_PX} px panel: a pose or the step is out of range",
            v.width_m,
            v.z1 - v.z0
        ));
    }
    Ok(v)
}

/// Largest panel side [px]: 5 m at the default 200 px/m, 10x the robot's extent.
const MAX_PANEL_PX: f64 = 1000.0;
/// Largest filmstrip [px]: 100 Mpx (300 MB of RGB), 14x the h_t run's 84 panels.
const MAX_CANVAS_PX: u64 = 100_000_000;

/// Every pose's outline, computed once for the view and the drawing.
fn outlines(path: &Path, model: &RobotModel, poses: &[&Pose]) -> Result<Vec<Outline>, PlotError> {
    poses.iter().map(|p| outline(model, p).map_err(|e| err(path, e))).collect()
}

/// Draw one panel: the robot at `pose` centred, the floor and step, and `lines` of text.
fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    model: &RobotModel,
    view: &View,
    step: Option<&StepDescription>,
    pose: &Pose,
    o: &Outline,
    lines: &[String],
) -> Result<(), String> {
    let e = |x: plotters::drawing::DrawingAreaErrorKind<DB::ErrorType>| x.to_string();
    area.fill(&WHITE).map_err(e)?;
    let cx = pose.root(model).translation.vector.x;
    let x0 = cx - 0.5 * view.width_m;
    let (_, h) = view.size();
    let px = |(x, z): (f64, f64)| -> (i32, i32) {
        (((x - x0) * view.px_per_m).round() as i32, h as i32 - ((z - view.z0) * view.px_per_m).round() as i32)
    };
    let ground = RGBColor(200, 200, 200);
    area.draw(&Rectangle::new([px((x0, view.z0)), px((x0 + view.width_m, 0.0))], ground.filled())).map_err(e)?;
    if let Some(s) = step.filter(|s| s.height_m > 0.0) {
        let c = RGBColor(184, 153, 115);
        area.draw(&Rectangle::new([px((s.riser_x_m, 0.0)), px((s.riser_x_m + s.depth_m, s.height_m))], c.filled())).map_err(e)?;
    }
    let colour = |side: Side| match side {
        Side::Far => RGBColor(150, 160, 185),
        Side::Body => RGBColor(120, 120, 130),
        Side::Near => RGBColor(35, 50, 95),
    };
    for layer in [Side::Far, Side::Body, Side::Near] {
        for (_, line) in o.legs.iter().filter(|(s, _)| *s == layer) {
            let pts: Vec<(i32, i32)> = line.iter().map(|&p| px(p)).collect();
            area.draw(&PathElement::new(pts, colour(layer).stroke_width(3))).map_err(e)?;
        }
        for (_, poly) in o.shapes.iter().filter(|(s, _)| *s == layer) {
            let pts: Vec<(i32, i32)> = poly.iter().map(|&p| px(p)).collect();
            area.draw(&Polygon::new(pts.clone(), colour(layer).mix(0.85).filled())).map_err(e)?;
            let mut closed = pts;
            if let Some(&f) = closed.first() {
                closed.push(f);
            }
            area.draw(&PathElement::new(closed, BLACK.stroke_width(1))).map_err(e)?;
        }
    }
    let font = (FONT, 13).into_font().color(&BLACK);
    for (k, l) in lines.iter().enumerate() {
        area.draw(&Text::new(l.clone(), (6, 4 + 16 * k as i32), font.clone())).map_err(e)?;
    }
    Ok(())
}

fn shorten(s: &str, n: usize) -> String {
    if s.chars().count() <= n { s.to_string() } else { format!("{}…", s.chars().take(n - 1).collect::<String>()) }
}

/// Write the filmstrip PNG: the panels of [`Film::panels`], `columns` wide. Returns the
/// number of panels. An error when the film has no pose.
pub fn filmstrip(path: &Path, film: &Film, o: &FilmOptions) -> Result<usize, PlotError> {
    prepare(path)?;
    let panels = film.panels();
    if panels.is_empty() {
        return Err(err(path, "no robot pose was heard (joint_states with odom of the same stamp)"));
    }
    let poses: Vec<&Pose> = panels.iter().map(|(_, p)| *p).collect();
    let shapes = outlines(path, &film.model, &poses)?;
    let view = view_for(&shapes, film.step.as_ref(), o.filmstrip_px_per_m, 36).map_err(|e| err(path, e))?;
    let (w, h) = view.size();
    let cols = o.columns.clamp(1, panels.len());
    let rows = panels.len().div_ceil(cols);
    let pixels = u64::from(w) * u64::from(h) * (cols * rows) as u64;
    if pixels > MAX_CANVAS_PX {
        return Err(err(path, format!("{} panels of {w} x {h} px exceed {MAX_CANVAS_PX} px", panels.len())));
    }
    let root = BitMapBackend::new(path, (w * cols as u32, h * rows as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(path, e))?;
    let cells = root.split_evenly((rows, cols));
    for (k, (((mark, pose), cell), shape)) in panels.iter().zip(&cells).zip(&shapes).enumerate() {
        let lines = [format!("{}. t = {:.2} s", k + 1, mark.t_s), shorten(&mark.label, 48)];
        draw_panel(cell, &film.model, &view, film.step.as_ref(), pose, shape, &lines).map_err(|e| err(path, e))?;
        cell.draw(&Rectangle::new([(0, 0), (w as i32 - 1, h as i32 - 1)], RGBColor(90, 90, 90).stroke_width(1)))
            .map_err(|e| err(path, e))?;
    }
    root.present().map_err(|e| err(path, e))?;
    Ok(panels.len())
}

/// Write an animated GIF of the run: one frame every `gif_frame_period_s` of sim time (and the
/// last pose), `gif_frame_delay_ms` apart, labelled with the sim time and the latest mark.
/// Returns the frame count.
pub fn gif(path: &Path, film: &Film, o: &FilmOptions) -> Result<usize, PlotError> {
    prepare(path)?;
    let every_s = o.gif_frame_period_s;
    if !(every_s.is_finite() && every_s > 0.0) {
        return Err(err(path, format!("frame period {every_s} s: need a positive number")));
    }
    let mut frames: Vec<&Pose> = vec![];
    let mut next = f64::NEG_INFINITY;
    for p in film.poses() {
        if p.t_s >= next {
            frames.push(p);
            next = p.t_s + every_s;
        }
    }
    if let (Some(last), Some(&f)) = (film.poses().last(), frames.last())
        && f.t_s < last.t_s
    {
        frames.push(last);
    }
    if frames.is_empty() {
        return Err(err(path, "no robot pose was heard (joint_states with odom of the same stamp)"));
    }
    let shapes = outlines(path, &film.model, &frames)?;
    let view = view_for(&shapes, film.step.as_ref(), o.gif_px_per_m, 36).map_err(|e| err(path, e))?;
    let marks = film.sorted_marks();
    let root = BitMapBackend::gif(path, view.size(), o.gif_frame_delay_ms).map_err(|e| err(path, e))?.into_drawing_area();
    for (p, shape) in frames.iter().zip(&shapes) {
        let mark = marks.iter().rev().find(|m| m.t_s <= p.t_s + 1e-9).map_or("", |m| m.label.as_str());
        let lines = [format!("t = {:.1} s", p.t_s), shorten(mark, 44)];
        draw_panel(&root, &film.model, &view, film.step.as_ref(), p, shape, &lines).map_err(|e| err(path, e))?;
        root.present().map_err(|e| err(path, e))?;
    }
    Ok(frames.len())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ros::robot_state::isometry;
    use cricket_msgs::builtin_interfaces::Time;
    use cricket_msgs::std_msgs::Header;

    fn model() -> RobotModel {
        RobotModel::from_urdf_file(&locomotion::model::default_urdf_path()).unwrap()
    }

    #[test]
    fn hull_of_a_square_with_inner_points_is_the_square() {
        let mut p = vec![(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (0.5, 0.5), (0.2, 0.7), (1.0, 0.5)];
        p.reverse();
        let h = convex_hull(p);
        assert_eq!(h.len(), 4, "{h:?}");
        // Counter-clockwise: positive shoelace area 1.
        let a: f64 = (0..h.len())
            .map(|i| {
                let (p, q) = (h[i], h[(i + 1) % h.len()]);
                p.0 * q.1 - q.0 * p.1
            })
            .sum::<f64>()
            / 2.0;
        assert!((a - 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_home_outline_spans_the_body_and_the_tracks_touch_the_floor() {
        let m = model();
        let home = m.home_pose();
        // Root at the height where the lowest collision point is on the floor, found here
        // by the outline itself, then checked against the body box of the URDF (0.5 m long).
        let pose = Pose::from_joints(&m, 0.0, &home, &Isometry3::identity()).unwrap();
        let o = outline(&m, &pose).unwrap();
        let body: Vec<&(f64, f64)> = o.shapes.iter().filter(|(s, _)| *s == Side::Body).flat_map(|(_, p)| p).collect();
        let (a, b) = body.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p.0), b.max(p.0)));
        assert!((b - a - 0.5).abs() < 1e-9, "body length {}", b - a);
        // Two legs per side, each as a line of 5 link frames; 3 track shapes per leg + body.
        assert_eq!(o.legs.iter().filter(|(s, _)| *s == Side::Near).count(), 2);
        assert_eq!(o.legs.iter().filter(|(s, _)| *s == Side::Far).count(), 2);
        assert!(o.legs.iter().all(|(_, l)| l.len() == 5));
        assert_eq!(o.shapes.len(), 1 + 4 * 3);
        // A cylinder of radius r seen from its axis' normal spans 2 r in z.
        let track_ends: Vec<f64> = o.shapes[1..]
            .iter()
            .map(|(_, p)| {
                let (lo, hi) = p.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), q| (a.min(q.1), b.max(q.1)));
                hi - lo
            })
            .collect();
        assert!(track_ends.iter().all(|&dz| dz > 0.098 - 1e-6), "{track_ends:?}");
    }

    fn stamp(t: f64) -> Time {
        Time::from_secs(t).unwrap()
    }

    #[test]
    fn poses_pair_by_stamp_and_marks_follow_modes_and_moves() {
        let m = model();
        let names: Vec<String> = m.movable_joints().iter().map(|j| j.name.clone()).collect();
        // 100 Hz: keeps every pose of this test's 10 ms apart stamps.
        let mut f = Film::new(m.clone(), 100.0).unwrap();
        let js = |t: f64, v: f64| JointState {
            header: Header::new(stamp(t), ""),
            name: names.clone(),
            position: vec![v; names.len()],
            ..Default::default()
        };
        let od = |t: f64, x: f64| {
            let mut o = Odometry { header: Header::new(stamp(t), "odom"), ..Default::default() };
            o.pose.pose.position.x = x;
            o.pose.pose.orientation.w = 1.0;
            o
        };
        f.joint_states(&js(0.01, 0.1));
        f.odom(&od(0.02, 9.0)); // no joint state of this stamp yet
        f.odom(&od(0.01, 1.0));
        f.joint_states(&js(0.02, 0.2));
        assert_eq!(f.poses().len(), 2);
        let first = Pose::from_joints(&m, 0.01, &vec![0.1; names.len()], &isometry([1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0])).unwrap();
        assert_eq!(f.poses()[0], first);
        assert_eq!(f.poses()[1].root(&m).translation.x, 9.0);
        let mode = |t: f64, mode: u8, gait: u8| LocomotionMode { header: Header::new(stamp(t), ""), mode, gait, ..Default::default() };
        f.mode(&mode(0.0, LocomotionMode::ROLLING, LocomotionMode::GAIT_NONE));
        f.mode(&mode(0.005, LocomotionMode::ROLLING, LocomotionMode::GAIT_NONE));
        f.mode(&mode(0.01, LocomotionMode::WALKING, LocomotionMode::GAIT_WHOLE_BODY));
        let st =
            |t: f64, state: u8, mv: &str| GaitStatus { header: Header::new(stamp(t), ""), state, r#move: mv.into(), ..Default::default() };
        f.gait_status(&st(0.01, GaitStatus::STATE_RUNNING, "shift body"));
        f.gait_status(&st(0.015, GaitStatus::STATE_RUNNING, "shift body"));
        f.gait_status(&st(0.02, GaitStatus::STATE_RUNNING, "swing FR"));
        f.gait_status(&st(0.03, GaitStatus::STATE_DONE, "swing FR"));
        // Heard after the mode of the same instant, but a move's end comes first.
        f.mode(&mode(0.03, LocomotionMode::ROLLING, LocomotionMode::GAIT_NONE));
        let labels: Vec<String> = f.panels().into_iter().map(|(m, _)| m.label).collect();
        assert_eq!(labels, ["rolling", "walking (whole_body)", "end of: shift body", "end of: swing FR", "rolling", "end"]);
        let panels = f.panels();
        // A mark takes the pose at or just after it; one after the last pose takes the last.
        assert_eq!(panels[2].1.t_s, 0.02);
        assert_eq!(panels[3].1.t_s, 0.02);
        // On top of the step: that milestone ends the film, no "end" panel.
        let ev = EventMsg { header: Header::new(stamp(0.03), ""), event: NegotiationEvent::Finished.code(), ..Default::default() };
        f.event(&ev);
        let labels: Vec<String> = f.panels().into_iter().map(|(m, _)| m.label).collect();
        assert_eq!(labels[3..], ["end of: swing FR", "on top of the step", "rolling"]);
    }

    #[test]
    fn a_tf_message_gives_the_pose_forward_kinematics_gives_and_the_rate_thins_both() {
        let m = model();
        let text = std::fs::read_to_string(locomotion::model::default_urdf_path()).unwrap();
        let names: Vec<String> = m.movable_joints().iter().map(|j| j.name.clone()).collect();
        let mut rs = crate::ros::robot_state::RobotState::new(&text, &names).unwrap();
        let q: Vec<f64> = (0..names.len()).map(|k| 0.1 * k as f64 - 0.5).collect();
        let root = isometry([0.3, -0.2, 0.18], [0.02, -0.05, 0.1, 0.99]);
        let mut f = Film::new(m.clone(), 20.0).unwrap();
        for k in 0..10 {
            f.tf(&rs.tf(stamp(0.01 * k as f64), &q, &root).unwrap().clone());
        }
        // 20 Hz of 100 Hz messages: t = 0 and 0.05 s.
        assert_eq!(f.poses().iter().map(|p| p.t_s).collect::<Vec<_>>(), [0.0, 0.05]);
        let fk = Pose::from_joints(&m, 0.0, &q, &root).unwrap();
        for (a, b) in f.poses()[0].links.iter().zip(&fk.links) {
            assert!((a.translation.vector - b.translation.vector).norm() < 1e-12);
        }
        // A message without one of the tree's edges is no pose.
        let mut cut = rs.tf(stamp(0.1), &q, &root).unwrap().clone();
        cut.transforms.pop();
        f.tf(&cut);
        assert_eq!(f.poses().len(), 2);
    }

    #[test]
    fn a_film_without_poses_is_a_clear_error() {
        let dir = std::env::temp_dir().join(format!("cricket-film-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let o = FilmOptions::load_default().unwrap();
        let e = filmstrip(&dir.join("x.png"), &Film::new(model(), 20.0).unwrap(), &o).unwrap_err();
        assert!(e.message.contains("no robot pose"), "{e}");
        let _ = std::fs::remove_dir_all(dir);
    }
}

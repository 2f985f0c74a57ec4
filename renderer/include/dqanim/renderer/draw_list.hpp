#pragma once
/// \file
/// What the renderer draws for one picture (a DrawList: "frame" in dqanim is a time sample of a
/// render): camera, lights, background and a list of draw items — the renderer's whole
/// input apart from the meshes it was given (see renderer.hpp). Plain data; the scene glue builds a
/// DrawList per time step from kinematics (poses, curves) and hands it to Renderer::render().
///
/// Spaces and units: the world is right-handed; a typical scene is z-up (the defaults assume so).
/// Lengths are in scene units, angles in degrees where a name says `_deg`, screen widths in pixels
/// of the output image where a name says `_px`. Colours are sRGB components in [0, 1]; opacity 1
/// is opaque. Transforms are glm::mat4 (column-major storage, acting on column vectors, p_world =
/// world_from_body · p_body); dqanim/preview/pose_conversion.hpp makes them from dual quaternions and
/// from row-major [R t; 0 1] matrices.
///
/// Ghosts (onion skin) and strobe stills are just more MeshInstances, with opacity < 1 for ghosts.
/// Translucent items are sorted back to front by the renderer.
///
/// Example:
///
///     renderer::DrawList frame;  // default camera, lights and background
///     frame.meshes.push_back({.mesh = cube, .world_from_body = glm::mat4(1.0f)});
///     frame.triads.push_back({});  // the world axes at the origin
///     auto image = renderer.render(frame);

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <vector>

namespace dqanim::renderer {

/// A mesh uploaded to a Renderer (Renderer::addMesh()); only valid with that renderer.
struct MeshHandle {
  std::uint32_t id = 0;  ///< 0 is "no mesh"
  bool valid() const { return id != 0; }
  bool operator==(const MeshHandle&) const = default;
};

/// The camera: a look-at view with a perspective or orthographic projection. The image's aspect
/// ratio comes from the renderer's size; near and far planes come from the frame's bounds unless
/// set explicitly.
struct Camera {
  enum class Projection { kPerspective, kOrthographic };
  Projection projection = Projection::kPerspective;
  glm::vec3 position{9.0f, -12.0f, 8.0f};  ///< eye, world
  glm::vec3 target{0.0f, 0.0f, 1.5f};      ///< the point at the image centre, world
  glm::vec3 up{0.0f, 0.0f, 1.0f};          ///< world direction that points up in the image
  float fov_deg = 35.0f;      ///< perspective: full vertical field of view, degrees (0, 180)
  float ortho_height = 8.0f;  ///< orthographic: the visible height in scene units at any depth
  float near_plane = 0.0f;    ///< distance along the view direction; 0 = from the frame's bounds
  float far_plane = 0.0f;     ///< distance along the view direction; 0 = from the frame's bounds
};

/// A directional light (the sun's kind: same direction everywhere, no falloff).
struct DirectionalLight {
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  ///< the way the light travels (need not be unit)
  float intensity = 1.0f;                  ///< multiplies colour; 0 switches the light off
  glm::vec3 colour{1.0f, 1.0f, 1.0f};      ///< linear RGB weights of the light
  /// true: `direction` is in camera space (x right, y up, −z into the picture), so the light moves
  /// with the camera; false: world space.
  bool camera_space = true;
};

/// The default lights: a key light from the upper left behind the camera, a weaker fill from
/// the lower right and a faint rim from behind, all camera-relative, so that every face the camera
/// sees is lit by the key or the fill, from any camera position.
std::vector<DirectionalLight> defaultLights();

/// A placed mesh: a body at a pose, a ghost, one pose of a strobe.
struct MeshInstance {
  MeshHandle mesh;                  ///< from Renderer::addMesh()
  glm::mat4 world_from_body{1.0f};  ///< the body's pose (any affine transform; scales allowed)
  glm::vec3 colour{0.89f, 0.56f, 0.21f};  ///< multiplies the mesh's per-vertex colours (white
                                          ///< when it has none); use white to keep file colours
  float opacity = 1.0f;  ///< 1 opaque; less: blended over what is behind (front surface only)
  bool outline = true;   ///< draw dark crease, boundary and silhouette edges
  /// The colour of those edges; empty: DrawList::outline_colour.
  std::optional<glm::vec3> outline_colour;
  float specular = 0.25f;   ///< Blinn–Phong specular weight (0 = matte)
  float shininess = 48.0f;  ///< Blinn–Phong exponent
  /// false: drawn flat in `colour` (times the mesh's colours), without lights or ambient — a
  /// shadow, a marker. Normals are then not used, but the transform must still be invertible.
  bool lit = true;
};

/// A polyline of constant screen width: a trail, a link between joints, grid lines. Occluded by
/// bodies (depth tested); antialiased by the renderer's multisampling.
struct Polyline {
  std::vector<glm::vec3> points;  ///< world; at least two to draw anything
  glm::vec3 colour{0.15f, 0.15f, 0.15f};
  float opacity = 1.0f;
  float width_px = 2.0f;  ///< in pixels of a 480-pixel-high image; scaled with height
  bool closed = false;    ///< join the last point back to the first (a loop)
};

/// A solid arrow from `origin` to `origin + vector` (shaft and conical head, lit like a body).
struct Arrow {
  glm::vec3 origin{0.0f};              ///< world
  glm::vec3 vector{0.0f, 0.0f, 1.0f};  ///< world; its length is the arrow's length
  glm::vec3 colour{0.2f, 0.2f, 0.2f};
  float opacity = 1.0f;
  float shaft_radius = 0.0f;  ///< scene units; 0 = 2.5% of the length
};

/// A frame's basis vectors e′₁, e′₂, e′₃ as red, green and blue arrows at its origin (thesis §2.2):
/// a body's moving frame or, at the identity, the world axes.
struct AxisTriad {
  glm::mat4 world_from_frame{1.0f};  ///< the frame's pose; its columns 0–2 are drawn
  float length = 1.0f;               ///< scene units, each arrow
  float opacity = 1.0f;
  float shaft_radius = 0.0f;  ///< scene units; 0 = 2.5% of the length
};

/// A straight line drawn as a long thin cylinder: a screw axis, a joint axis. It runs from
/// `point − half_length·d` to `point + half_length·d`, d = direction/|direction|.
struct AxisLine {
  glm::vec3 point{0.0f};                  ///< a point on the line, world
  glm::vec3 direction{0.0f, 0.0f, 1.0f};  ///< world, need not be unit (nonzero)
  float half_length = 5.0f;               ///< scene units
  float radius = 0.03f;                   ///< scene units
  glm::vec3 colour{0.55f, 0.25f, 0.75f};
  float opacity = 1.0f;
};

/// A square ground grid of lines in the plane through `origin` spanned by `u` and `v`.
struct Grid {
  glm::vec3 origin{0.0f};         ///< its centre, world
  glm::vec3 u{1.0f, 0.0f, 0.0f};  ///< first in-plane direction (unit)
  glm::vec3 v{0.0f, 1.0f, 0.0f};  ///< second in-plane direction (unit)
  float spacing = 1.0f;           ///< scene units between lines
  int half_count = 6;             ///< lines on each side of the centre line (extent ±n·spacing)
  glm::vec3 colour{0.62f, 0.64f, 0.68f};
  float opacity = 1.0f;
  float width_px = 1.0f;  ///< as Polyline::width_px
};

/// Everything one image shows.
struct DrawList {
  Camera camera;
  std::vector<DirectionalLight> lights = defaultLights();
  glm::vec3 ambient{0.28f, 0.28f, 0.30f};        ///< linear ambient light added to every surface
  glm::vec4 background{1.0f, 1.0f, 1.0f, 1.0f};  ///< sRGB + alpha, written exactly (8-bit)
  float outline_width_px = 1.5f;  ///< outline width in pixels of a 480-high image (scaled)
  glm::vec3 outline_colour{0.08f, 0.08f, 0.1f};

  std::vector<MeshInstance> meshes;
  std::vector<Polyline> polylines;
  std::vector<Arrow> arrows;
  std::vector<AxisTriad> triads;
  std::vector<AxisLine> axis_lines;
  std::vector<Grid> grids;
};

}  // namespace dqanim::renderer

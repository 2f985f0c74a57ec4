// A motion polynomial's linkage in a scene view's frame (scene key `linkage`, see
// scene_view.hpp): an open revolute chain as joint axes and a polyline of links, a closed loop
// (every factorization's chain) as rods and pins; in the look of overlay_style.hpp.
#include <algorithm>

#include "dqanim/preview/pose_conversion.hpp"
#include "dqanim/preview/scene_view.hpp"
#include "overlay_style.hpp"
#include "scene_view_support.hpp"

namespace dqanim::preview {
namespace {

using detail::colour;

/// Links shorter than this (scene units) are not drawn: their two axes meet, and a rod of no
/// length has no direction.
constexpr double kShortestRod = 1e-9;

/// A link drawn as a solid rod from `from` to `to` (nothing when they coincide: meeting axes).
void addRod(renderer::DrawList& frame, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
            float radius, const glm::vec3& colour) {
  const Eigen::Vector3d d = to - from;
  if (!(d.norm() > kShortestRod)) return;
  renderer::AxisLine rod;
  rod.point = toVec3(0.5 * (from + to));
  rod.direction = toVec3(d);
  rod.half_length = static_cast<float>(0.5 * d.norm());
  rod.radius = radius;
  rod.colour = colour;
  frame.axis_lines.push_back(rod);
}

/// The open chain's joint axes at `t`, in the world (they live in the body's parent frame).
std::vector<Line<double>> worldChainAxes(const scene::PolynomialMotion& polynomial, double t,
                                         const DualQuaterniond& world_T_parent) {
  std::vector<Line<double>> axes = polynomial.jointAxes(t);
  for (Line<double>& axis : axes) axis = axis.transformed(world_T_parent);
  return axes;
}

/// The closed loop's joint axes at `t`, in the world: chain 0's axes from the fixed link to the
/// end effector, then every other chain's back from the end effector to the fixed link (two
/// chains for a Bennett linkage).
std::vector<Line<double>> worldLoopAxes(const scene::PolynomialMotion& polynomial, double t,
                                        const DualQuaterniond& world_T_parent) {
  std::vector<Line<double>> loop;
  for (std::size_t c = 0; c < polynomial.chainCount(); ++c) {
    std::vector<Line<double>> axes = polynomial.jointAxes(t, c);
    for (Line<double>& axis : axes) axis = axis.transformed(world_T_parent);
    if (c > 0) std::reverse(axes.begin(), axes.end());
    loop.insert(loop.end(), axes.begin(), axes.end());
  }
  return loop;
}

/// The foot on axes[k] of the common normal with axes[other] (indices modulo the count, so that a
/// loop closes).
Eigen::Vector3d footOfNormal(const std::vector<Line<double>>& axes, std::size_t k,
                             std::size_t other) {
  const Line<double>& a = axes[k % axes.size()];
  return Eigen::Vector3d(a.point() + a.direction * a.footParameter(axes[other % axes.size()]));
}

}  // namespace

void SceneView::addLinkage(renderer::DrawList& frame, std::size_t i, double t,
                           const std::vector<DualQuaterniond>& poses) const {
  const scene::PolynomialMotion* polynomial = motion_.polynomialMotion(i);
  if (polynomial == nullptr || !polynomial->linkage()) return;
  const DualQuaterniond world_T_parent = detail::worldTMotionFrame(motion_, i, t);
  const Eigen::Vector3d body = poses[i].translation();
  if (polynomial->chainCount() > 1) {
    addClosedLoop(frame, i, worldLoopAxes(*polynomial, t, world_T_parent),
                  polynomial->factors().size(), body);
  } else {
    addOpenChain(frame, i, worldChainAxes(*polynomial, t, world_T_parent), body);
  }
}

void SceneView::addOpenChain(renderer::DrawList& frame, std::size_t i,
                             const std::vector<Line<double>>& axes,
                             const Eigen::Vector3d& body) const {
  const std::size_t n = axes.size();
  // Feet of the common normals: on axis k towards axis k − 1 and towards axis k + 1.
  std::vector<Eigen::Vector3d> path;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d in =
        k > 0 ? footOfNormal(axes, k, k - 1) : (n > 1 ? footOfNormal(axes, 0, 1) : axes[0].point());
    Eigen::Vector3d out;
    if (k + 1 < n) {
      out = footOfNormal(axes, k, k + 1);
    } else {
      // The last joint to the end effector: the foot of the perpendicular from the body origin.
      const Line<double>& a = axes[k];
      out = a.point() + a.direction * a.direction.dot(body - a.point());
    }
    path.push_back(in);
    path.push_back(out);
    // Each joint's axis, centred between its feet.
    renderer::AxisLine line;
    line.point = toVec3(0.5 * (in + out));
    line.direction = toVec3(axes[k].direction);
    line.half_length = OverlayStyle::kChainJointHalfLengthShare * extent_;
    line.radius = OverlayStyle::kChainJointRadiusShare * extent_;
    line.colour = OverlayStyle::kJointColour;
    frame.axis_lines.push_back(line);
  }
  path.push_back(body);
  renderer::Polyline links;
  for (const Eigen::Vector3d& p : path) links.points.push_back(toVec3(p));
  links.colour = OverlayStyle::kChainLinkShade * colour(scene_.bodies[i].color);
  links.width_px = OverlayStyle::kChainLinkWidthPx;
  frame.polylines.push_back(std::move(links));
}

void SceneView::addClosedLoop(renderer::DrawList& frame, std::size_t i,
                              const std::vector<Line<double>>& loop, std::size_t chain0,
                              const Eigen::Vector3d& body) const {
  const std::size_t n = loop.size();
  const glm::vec3 body_colour = colour(scene_.bodies[i].color);
  const glm::vec3 link_colour = OverlayStyle::kLoopLinkShade * body_colour;
  for (std::size_t k = 0; k < n; ++k) {
    // Link k joins axis k and axis k + 1 along their common normal; the one after chain 0's last
    // axis is the coupler (the end effector's body), the last one the fixed link.
    const bool fixed = k + 1 == n;
    const bool coupler = k + 1 == chain0;
    const glm::vec3 c = fixed     ? OverlayStyle::kFixedLinkColour
                        : coupler ? body_colour
                                  : link_colour;
    addRod(frame, footOfNormal(loop, k, k + 1), footOfNormal(loop, k + 1, k),
           OverlayStyle::kLoopLinkRadiusShare * extent_, c);
    // The joint: a pin along axis k + 1 spanning the feet of its two links.
    const Eigen::Vector3d in = footOfNormal(loop, k + 1, k), out = footOfNormal(loop, k + 1, k + 2);
    const Eigen::Vector3d d = loop[(k + 1) % n].direction;
    const double half = 0.5 * (out - in).norm() + OverlayStyle::kPinOverhangShare * extent_;
    addRod(frame, 0.5 * (in + out) - half * d, 0.5 * (in + out) + half * d,
           OverlayStyle::kPinRadiusShare * extent_, OverlayStyle::kJointColour);
  }
  // The end effector is rigid with the coupler but its origin need not lie on the coupler's rod:
  // a thinner rod from the nearest point of that rod to the origin shows that they move as one.
  const Eigen::Vector3d from = footOfNormal(loop, chain0 - 1, chain0);
  const Eigen::Vector3d to = footOfNormal(loop, chain0, chain0 - 1);
  const Eigen::Vector3d along = to - from;
  const double s = along.squaredNorm() > 0.0
                       ? std::clamp(along.dot(body - from) / along.squaredNorm(), 0.0, 1.0)
                       : 0.0;
  addRod(frame, from + s * along, body, OverlayStyle::kConnectorRadiusShare * extent_, body_colour);
}

}  // namespace dqanim::preview

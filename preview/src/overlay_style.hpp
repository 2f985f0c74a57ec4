#pragma once
/// \file
/// The look of everything a scene view draws besides the bodies' meshes (scene_view.hpp): frame
/// arrows, trails, ghosts, contact shadows, screw axes, linkages, world axes and the ground grid.
/// Every size, width, opacity and colour of those overlays is named here once, with the reason for
/// its value, so that a picture's look is read (and changed) in one place.
///
/// Units: a `...Share` is a share of the motion's extent (the largest side of the bounds of every
/// mesh over the time range and of the trails), so that overlays keep their size relative to the
/// scene whatever its units; a `...Px` is a line width in pixels of a 480-pixel-high image
/// (renderer::Polyline::width_px), so that lines stay as thick whatever the scene's size; a
/// `...Shade` multiplies the body's own colour; colours are sRGB components in [0, 1].

#include <glm/vec3.hpp>

namespace dqanim::preview {

struct OverlayStyle {
  // --- Frame arrows (`axes`) ---

  /// Added to the body's opacity for its arrows (capped at 1): the arrows show the body's frame,
  /// not its mesh, so they stay readable on a translucent or even invisible body.
  static constexpr float kAxesOpacityBoost = 0.25f;

  // --- Trails (`trail`) ---

  /// A trail's colour: the body's, darkened, so that the path stays visible where it runs over
  /// the body itself and still tells which body it belongs to.
  static constexpr float kTrailShade = 0.55f;
  /// The travelled part of a trail (and a strobe's whole trail): the solid line of the motion,
  /// thicker than the faint rest so the current time reads at a glance.
  static constexpr float kTrailPastWidthPx = 2.5f;
  /// The part still to come: thinner than the travelled part...
  static constexpr float kTrailFutureWidthPx = 1.5f;
  /// ... and faint: it shows where the body goes without competing with where it has been.
  static constexpr float kTrailFutureOpacity = 0.25f;

  // --- Ghosts (`ghosts: N`) ---

  /// Ghost k of N (k = 0 the oldest) has the body's opacity times
  /// kGhostOpacityBase + kGhostOpacityRange·(k + 1)/N: the oldest stays just visible, the newest
  /// reaches 0.42 of the body's opacity, so that even many stacked ghosts stay fainter than the
  /// body they trail.
  static constexpr float kGhostOpacityBase = 0.12f;
  static constexpr float kGhostOpacityRange = 0.3f;

  // --- Contact shadows (`ground_shadow`) ---

  /// How far below the ground plane a shadow lies: just enough for the depth test to keep the
  /// grid's lines drawn over it (ground_shadow.hpp), too little to show as a gap under a body
  /// that touches the ground.
  static constexpr float kShadowDropShare = 2e-3f;

  // --- Screw axes (`screw_axis`) ---

  /// Half the drawn piece of a screw axis (a line, infinite in principle): centred on the body,
  /// long enough to read as a line through the motion. The framing takes the piece in, so a
  /// longer one would shrink the scene.
  static constexpr float kScrewAxisHalfLengthShare = 0.3f;
  /// A thin line, not a body.
  static constexpr float kScrewAxisRadiusShare = 0.006f;
  /// Purple: apart from the red, green and blue of the frame arrows and from the dark joints.
  static constexpr glm::vec3 kScrewAxisColour{0.55f, 0.25f, 0.75f};

  // --- Linkages (`linkage`): joints, an open chain, a closed loop ---

  /// Joint axes and pins: a dark blue-grey that reads as the hardware between the coloured links.
  static constexpr glm::vec3 kJointColour{0.2f, 0.22f, 0.3f};

  /// An open chain's links (one polyline along the common normals): darker than the body and its
  /// trail (kTrailShade), so that links and trail of one colour stay apart.
  static constexpr float kChainLinkShade = 0.45f;
  /// The links are the linkage's bodies: thicker than any trail.
  static constexpr float kChainLinkWidthPx = 5.0f;
  /// Half the drawn piece of each joint axis of an open chain, centred between the feet of its
  /// two links: about the size of a link, shorter than a screw axis.
  static constexpr float kChainJointHalfLengthShare = 0.14f;
  /// Thin lines, like a screw axis.
  static constexpr float kChainJointRadiusShare = 0.005f;

  /// A closed loop's moving links: the body's colour darkened, so that the coupler, which carries
  /// the end effector and is drawn in the body's own colour, stands out among them.
  static constexpr float kLoopLinkShade = 0.6f;
  /// The fixed link (the frame the loop is mounted on): a neutral light grey, as it does not move.
  static constexpr glm::vec3 kFixedLinkColour{0.62f, 0.63f, 0.66f};
  /// A loop's links are solid rods, the thickest overlay: they are the loop's bodies.
  static constexpr float kLoopLinkRadiusShare = 0.012f;
  /// How far a pin reaches past the feet of its two links on each side, so that a joint whose
  /// links meet at one point (a pin of no length) still shows. Double, as the pin's length is.
  static constexpr double kPinOverhangShare = 0.04;
  /// Pins thinner than the links, so that they read as axes through the rods.
  static constexpr float kPinRadiusShare = 0.006f;
  /// The rod from the coupler to the end effector's origin: thinner than a link, as it is not a
  /// link of the loop, but thicker than a pin.
  static constexpr float kConnectorRadiusShare = 0.008f;

  // --- World axes (`world_axes`) and ground grid (`ground`) ---

  /// The world axes' length without `axes_length`: a round (niceStep()) quarter of the extent,
  /// long enough to see, short enough to leave the motion the picture.
  static constexpr float kWorldAxesShare = 0.25f;
  /// How far the grid reaches from its centre: 0.6 of the motion's larger horizontal side, that
  /// is 10% of that side past the motion on each side.
  static constexpr float kGridReachShare = 0.6f;
  /// The grid's spacing is the round step (niceStep()) at most reach / kGridStepsPerReach, so the
  /// reach spans 5 to 12.5 spacings: a scale to read positions by, without clutter.
  static constexpr float kGridStepsPerReach = 5.0f;
  /// One line more on each side than the reach needs, so that rounding the grid's centre to the
  /// spacing never leaves the motion's edge off the grid.
  static constexpr int kGridExtraLines = 1;
};

}  // namespace dqanim::preview

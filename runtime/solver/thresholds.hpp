// Every number the solver decides with, in one place (docs/solver.md has the same table
// with the reasons). Distances in metres, angles in radians, speeds in m/s.
#pragma once

namespace construe::solver::thresholds {

// --- Spatial relations between objects (descriptor filters, questions) --------------
// "near": the footprints are at most this far apart (edge to edge).
inline constexpr double kNearGap = 1.5;
// "next to": the footprints are at most this far apart.
inline constexpr double kNextToGap = 0.5;
// Directional relations (north_of, behind, left_of, ...): the direction from the
// landmark's centre to the object's centre is within this angle of the relation's axis.
inline constexpr double kConeHalfAngle = 0.7853981633974483;  // 45 degrees
// The view-dependent ones (behind, in front of, left of, right of) also need the
// footprints at most this far apart: "the box behind box3" is not one across the room.
inline constexpr double kViewRelationGap = 3.0;
// "between A and B": the object's centre projects inside the segment A-B, at most this
// far from it.
inline constexpr double kBetweenHalfWidth = 1.0;
// A side relation used as a filter ("the box on the north side of X") is the directional
// relation (north_of) and near (kNearGap) together.
// "at location x y": the object's footprint is at most this far from the point.
inline constexpr double kAtPointGap = 0.5;

// --- Sizes -------------------------------------------------------------------------
// Two sizes differ (bigger, smaller, biggest) only by more than this.
inline constexpr double kSizeTolerance = 0.01;
// big/small are relative to a comparison class: the objects the rest of the description
// picks out ("the big yellow box": the yellow boxes) when their sizes differ, else the
// objects of the type. An object is big when its side is above the midpoint of the
// smallest and largest sides of that class, small when below.
// When the type's sides spread by less than this fraction of the largest, there is no
// relative difference, and the absolute threshold below decides.
inline constexpr double kRelativeSizeSpread = 0.1;
inline constexpr double kAbsoluteBigSide = 0.75;

// --- Goals for the robot -------------------------------------------------------------
// Moving to an object (at, near, next to, sides, behind...): the robot's footprint stops
// this far from the object's footprint.
inline constexpr double kApproachGap = 0.15;
// Before a push the robot waits with its face this far from the box's face.
inline constexpr double kPushStandoff = 0.2;
// Robots keep at least this much space around the circle they sweep when turning.
inline constexpr double kRobotClearance = 0.03;
// A pushed box keeps at least this far from every other object on its way.
inline constexpr double kBoxClearance = 0.1;
// A box this close to a wall after a stalled push "stopped at the wall".
inline constexpr double kWallContact = 0.05;
// A push or a move ends "short" when it is this much less than asked.
inline constexpr double kShortfall = 0.05;

// --- Defaults for commands --------------------------------------------------------------
inline constexpr double kDefaultPushDistance = 1.0;  // "push the box north"
inline constexpr double kDefaultMoveDistance = 1.0;  // "move north"
inline constexpr double kDefaultSpeed = 0.5;         // the n-tuple's speed (0..1)
// Travel speed for an n-tuple speed s: kBaseTravelSpeed + kTravelSpeedPerUnit * s;
// pushes go at kPushSpeedFactor of that, at most kMaxPushSpeed.
inline constexpr double kBaseTravelSpeed = 0.2;
inline constexpr double kTravelSpeedPerUnit = 1.2;
inline constexpr double kPushSpeedFactor = 0.6;
inline constexpr double kMaxPushSpeed = 0.5;

// --- Planning ---------------------------------------------------------------------------
// Cell side of the occupancy grids (robot paths and box push paths).
inline constexpr double kGridResolution = 0.1;
// Extra cost (in metres of path) of every change of push direction: the robot has to
// drive around the box to its other side.
inline constexpr double kTurnPenalty = 1.5;
// Backing away from an object the robot touches: tried in these steps, up to the limit.
inline constexpr double kBackOffStep = 0.1;
inline constexpr double kBackOffLimit = 0.6;
// Sweeps of a pushed box along a straight line are checked at this spacing.
inline constexpr double kSweepStep = 0.05;

}  // namespace construe::solver::thresholds

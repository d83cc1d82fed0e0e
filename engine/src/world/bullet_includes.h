// Private to engine/src/world/: the one place that includes Bullet's headers.
//
// Bullet's headers do not compile cleanly under the project's warning set (-Wshadow,
// -Wconversion, -Wextra ...). CMake passes their directory with -isystem (imported target), and
// this wrapper marks itself as a system header too. GCC 12 still reports some middle-end warnings
// (-Wmaybe-uninitialized in btBoxShape::getPlane, emitted when one of our classes derives from a
// Bullet shape) at their location inside Bullet's headers; the diagnostic pragmas below silence
// exactly those locations. Our own code keeps every warning. The headers come from the pkg-config
// package `bullet-float64`, which also defines BT_USE_DOUBLE_PRECISION for us.
#pragma once
#pragma GCC system_header

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <btBulletDynamicsCommon.h>

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <LinearMath/btConvexHullComputer.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <LinearMath/btScalar.h>

#pragma GCC diagnostic pop

#ifndef BT_USE_DOUBLE_PRECISION
#error "engine/src/world must be compiled against double-precision Bullet (pkg-config bullet-float64)"
#endif

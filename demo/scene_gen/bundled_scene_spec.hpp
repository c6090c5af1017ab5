// The bundled demo scene's contract: every value the generator
// (bundled_scene.cpp) writes into postfx_demo.gltf / .glb that a test or the
// demo may want to predict. Tests compute expected motion from these numbers,
// never from the file alone.
//
// Conventions are glTF's: metres, seconds, radians, +Y up, right-handed; the
// camera looks down its local -Z. Quaternions below are described by angle and
// axis; the file stores them as (x, y, z, w) floats.
//
// Which motions are exact (the interpolated value equals the stated formula up
// to float rounding of the stored keys, at every time, not only at keys):
//   - mover: translation = kMoverStart + (kMoverSpeed * t, 0, 0). Two LINEAR
//     keys at t = 0 and t = kDuration; every key value is a float exactly, so
//     the velocity computed from the keys is exactly kMoverSpeed.
//   - spinner: rotation about +Y by kSpinRate * t. LINEAR keys every
//     kSpinKeyStep seconds (45 degrees apart); slerp between keys turns at
//     constant angular speed about the same axis, so the rate is exact.
//   - camera: translation linear between kCameraPositions[0] and [1]; rotation
//     = yaw(t) * pitch with yaw linear from kCameraYaw[0] to [1] (two LINEAR
//     keys; slerp(a*p, b*p) = slerp(a, b)*p, so the yaw rate is constant).
//   - blob's morph weights: piecewise linear between kBlobWeightKeys (LINEAR).
//   - lamp's scale: piecewise constant (STEP) from kLampScaleKeys.
// Not exact: the tentacle's joints use CUBICSPLINE rotation keys (Hermite
// curves through samples of a sine, with the sine's derivative as tangents),
// an approximation of kTentacleBendAmplitude * sin(2 pi t / kDuration + phase).
//
// Every animation channel lives in the one animation kAnimationName, and every
// sampler's keys run from exactly 0 to exactly kDuration.
#pragma once

#include <array>
#include <cstddef>

namespace postfx::demo::bundled {

using Vec3 = std::array<double, 3>;

inline constexpr double kPi = 3.14159265358979323846;

// --- files (written into the generator's OUT_DIR) --------------------------
inline constexpr const char* kGltfFile = "postfx_demo.gltf";  // JSON + external .bin
inline constexpr const char* kBinFile = "postfx_demo.bin";    // the .gltf's buffer
inline constexpr const char* kGlbFile = "postfx_demo.glb";    // the same scene, one binary container

// --- node, mesh and animation names -----------------------------------------
inline constexpr const char* kGround = "ground";
inline constexpr const char* kMover = "mover";
inline constexpr const char* kSpinner = "spinner";
inline constexpr const char* kCamera = "camera";
inline constexpr const char* kLamp = "lamp";
inline constexpr const char* kNearPost = "near_post";
inline constexpr const char* kFarTower = "far_tower";
inline constexpr const char* kHotPlate = "hot_plate";
inline constexpr const char* kGlassOrb = "glass_orb";
inline constexpr const char* kFirePit = "fire_pit";
inline constexpr const char* kTentacle = "tentacle";          // the skinned mesh's node
inline constexpr const char* kTentacleRig = "tentacle_rig";   // parent of the mesh node and the joint chain
inline constexpr std::array<const char*, 3> kTentacleJoints = {"tentacle_joint0", "tentacle_joint1",
                                                               "tentacle_joint2"};
inline constexpr const char* kBlob = "blob";
inline constexpr const char* kAnimationName = "postfx_demo";

// Every node that carries a mesh or the camera (the joints are listed above).
inline constexpr std::array<const char*, 12> kNamedNodes = {
    kGround, kMover, kSpinner, kCamera, kLamp, kNearPost, kFarTower,
    kHotPlate, kGlassOrb, kFirePit, kTentacle, kBlob};

// --- timing -------------------------------------------------------------------
inline constexpr double kDuration = 4.0;  // seconds; the last key of every sampler

// --- ground: a square plane at y = 0, textured with a generated brick image ----
inline constexpr double kGroundSize = 120.0;                 // edge length, metres
inline constexpr Vec3 kGroundCenter = {0.0, 0.0, -20.0};     // node translation
inline constexpr std::size_t kGroundSubdivisions = 8;        // quads per edge
inline constexpr double kGroundUvRepeat = 60.0;              // texture repeats per edge
inline constexpr std::size_t kGroundTextureSize = 128;       // pixels (square, RGBA8 PNG)

// --- mover: a cube translating along +X ---------------------------------------
inline constexpr double kMoverSize = 0.8;                    // cube edge
inline constexpr Vec3 kMoverStart = {-4.5, 0.4, 4.0};        // translation at t = 0
inline constexpr double kMoverSpeed = 2.0;                   // m/s along +X
inline constexpr Vec3 kMoverEnd = {kMoverStart[0] + kMoverSpeed * kDuration, kMoverStart[1], kMoverStart[2]};

// --- spinner: a T-shaped bar turning about +Y ---------------------------------
inline constexpr Vec3 kSpinnerPosition = {2.2, 1.0, 2.0};
inline constexpr double kSpinRate = kPi / 2.0;               // rad/s about +Y; angle(0) = 0
inline constexpr double kSpinKeyStep = 0.5;                  // seconds between keys (45 degrees)
inline constexpr std::size_t kSpinKeyCount = 9;              // t = 0, 0.5, ..., kDuration
inline constexpr double kSpinnerBarLength = 1.2;             // the bar along local X
inline constexpr double kSpinnerThickness = 0.2;             // bar and stem cross-section
inline constexpr double kSpinnerStemLength = 0.5;            // the stem along local +Z

// --- camera: perspective, slow dolly + pan, small yaw -------------------------
inline constexpr double kCameraYfov = 0.7;                   // radians
inline constexpr double kCameraZnear = 0.1;
inline constexpr double kCameraZfar = 200.0;                 // no aspectRatio: the viewport's
inline constexpr std::array<double, 2> kCameraKeyTimes = {0.0, kDuration};
inline constexpr std::array<Vec3, 2> kCameraPositions = {Vec3{-0.3, 1.6, 9.0}, Vec3{0.3, 1.5, 8.0}};
inline constexpr double kCameraPitch = -0.12;                // about local X, fixed (looks down)
inline constexpr std::array<double, 2> kCameraYaw = {0.04, -0.04};  // about +Y at the key times

// --- lamp: an emissive sphere for bloom, its scale blinking (STEP) -------------
inline constexpr Vec3 kLampPosition = {-2.0, 2.4, 0.0};
inline constexpr double kLampRadius = 0.2;
inline constexpr double kLampEmissiveStrength = 8.0;         // KHR_materials_emissive_strength; factor 1
inline constexpr std::array<double, 5> kLampScaleKeyTimes = {0.0, 1.0, 2.0, 3.0, kDuration};
inline constexpr std::array<double, 5> kLampScaleKeys = {1.0, 0.75, 1.0, 0.75, 1.0};  // uniform scale

// --- depth of field: one object near the camera, one far ----------------------
inline constexpr Vec3 kNearPostPosition = {-0.25, 0.0, 7.1}; // base of a vertical cylinder
inline constexpr double kNearPostRadius = 0.08;
inline constexpr double kNearPostHeight = 2.0;
// Horizontal distance camera -> post axis: 1.9 m at t = 0, ~1.42 m at
// t = kDuration / 2, ~1.05 m at t = kDuration.
inline constexpr Vec3 kFarTowerPosition = {5.0, 0.0, -52.0}; // base centre of a box
inline constexpr Vec3 kFarTowerSize = {3.0, 14.0, 3.0};     // ~60 m from the camera

// --- scene masks (material extras {"postfx": {...}}) ---------------------------
inline constexpr Vec3 kHotPlatePosition = {-1.6, 0.0, 2.6};  // base centre of a thin box
inline constexpr Vec3 kHotPlateSize = {1.6, 0.05, 1.2};
inline constexpr double kHotPlateHeat = 1.0;                 // extras.postfx.heat
inline constexpr Vec3 kGlassOrbPosition = {0.6, 0.5, 1.5};   // sphere centre (resting on the ground)
inline constexpr double kGlassOrbRadius = 0.5;
inline constexpr double kGlassOrbGlass = 1.0;                // extras.postfx.glass
inline constexpr Vec3 kFirePitPosition = {-3.2, 0.0, 1.0};   // base centre of a cone
inline constexpr double kFirePitRadius = 0.35;
inline constexpr double kFirePitHeight = 0.5;
inline constexpr double kFirePitFire = 1.0;                  // extras.postfx.fire
inline constexpr double kFirePitEmissiveStrength = 3.0;      // emissive factor (1, 0.45, 0.1)

// --- tentacle: a skinned segmented column, 3 joints ----------------------------
inline constexpr Vec3 kTentaclePosition = {-0.8, 0.0, -0.5}; // the rig node's translation
inline constexpr double kTentacleRadius = 0.15;
inline constexpr double kTentacleHeight = 2.4;               // along the rig's +Y
inline constexpr std::size_t kTentacleRings = 24;            // height segments
inline constexpr std::size_t kTentacleSides = 12;
// Joint j's rest translation relative to its parent (joint 0: to the rig):
inline constexpr double kTentacleBoneLength = 0.8;           // joint j sits at y = j * 0.8 in the rig
inline constexpr std::size_t kTentacleInfluences = 4;        // JOINTS_0/WEIGHTS_0 slots (3 used)
inline constexpr double kTentacleBendAmplitude = 0.35;       // radians about +Z per joint
inline constexpr std::array<double, 3> kTentacleBendPhase = {0.0, 0.9, 1.8};  // radians
inline constexpr std::size_t kTentacleKeyCount = 9;          // CUBICSPLINE keys, every 0.5 s

// --- blob: a morphed sphere, 2 targets -----------------------------------------
inline constexpr Vec3 kBlobPosition = {3.0, 0.7, -0.5};
inline constexpr double kBlobRadius = 0.5;
inline constexpr double kBlobStretchY = 0.4;   // target 0: y scaled by (1 + 0.4)
inline constexpr double kBlobBulgeXZ = 0.3;    // target 1: x and z scaled by (1 + 0.3)
inline constexpr std::array<double, 5> kBlobWeightKeyTimes = {0.0, 1.0, 2.0, 3.0, kDuration};
inline constexpr std::array<std::array<double, 2>, 5> kBlobWeightKeys = {
    std::array<double, 2>{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}, {0.0, 0.0}};

}  // namespace postfx::demo::bundled

// A noise model of a Kinect-class structured-light depth sensor, so that
// rendered depth looks like the real frames (mOSD was recorded with one).
//
// Axial noise: C. V. Nguyen, S. Izadi, D. Lovell, "Modeling Kinect Sensor Noise
// for Improved 3D Reconstruction and Tracking", 3DIMPVT 2012:
//   sigma_z(z) = 0.0012 + 0.0019 (z - 0.4)^2 metres (surfaces at 10-60 degrees),
// lateral noise about 0.8 px. Quantisation: the sensor measures disparity in
// 1/8 pixel steps, d = f b / z (K. Khoshelham, S. O. Elberink, "Accuracy and
// Resolution of Kinect Depth Data for Indoor Mapping Applications", Sensors
// 2012), so the depth step grows with z^2 (about 3 mm at 1 m, 11 mm at 2 m).
// Edge drop-out: pixels at depth discontinuities often come back invalid.
// Correlated axial noise (optional): the sensor finds each pixel's disparity
// by matching a block of the speckle pattern around it (9x9 pixels on the
// Kinect, Konolige and Mihelich's technical notes of ROS kinect_calibration),
// so neighbouring pixels share most of their error: a flat surface reads as
// gently undulating, not as per-pixel grain.
#pragma once

#include <cstdint>

#include "gopla/types/camera.hpp"
#include "gopla/types/image.hpp"

namespace gopla::geometry {

enum class DepthQuantisation : std::uint8_t { None, Disparity };

struct DepthNoiseOptions {
  // Axial Gaussian noise sigma(z) = axial_a + axial_b (z - axial_z0)^2 (metres); axial_a = axial_b = 0: none.
  double axial_a = 0.0012;
  double axial_b = 0.0019;
  double axial_z0 = 0.4;
  // Half-width (pixels) of the block over which the axial error is shared:
  // each pixel's draw is the mean of the independent draws of the
  // (2r+1)x(2r+1) pixels around it, rescaled to unit variance; 0: independent
  // per pixel.
  int axial_correlation_px = 0;
  // Lateral noise: each pixel reads the clean depth of a neighbour offset by
  // round(N(0, sigma)) pixels in u and v (jagged object boundaries); 0: none.
  double lateral_sigma_px = 0.8;
  // Disparity quantisation (then the depth unit's own rounding).
  DepthQuantisation quantisation = DepthQuantisation::Disparity;
  double disparity_focal_px = 580.0;  // IR camera focal length
  double baseline = 0.075;            // projector-camera baseline, metres
  double disparity_step_px = 0.125;   // 1/8 pixel
  // A pixel whose 4-neighbourhood (within edge_width_px) holds a jump larger
  // than edge_jump_ratio * z, or an invalid pixel, is dropped with this probability.
  double edge_dropout = 0.5;
  double edge_jump_ratio = 0.03;
  int edge_width_px = 1;
  // Working range of the sensor (metres); outside it the pixel is invalid.
  double min_range = 0.4;
  double max_range = 4.5;
};

// sigma_z(z) of the options, metres.
[[nodiscard]] double axial_sigma(const DepthNoiseOptions& options, double z);

// The depth value (metres) the sensor reports for a true depth z after disparity quantisation.
[[nodiscard]] double quantise_depth(const DepthNoiseOptions& options, double z);

// Applies the model to a depth image in the camera's depth units (0 = invalid),
// deterministically from `seed`. With `instances` (the same size), each
// pixel's instance id moves with its depth: a pixel that reads a neighbour's
// depth (lateral noise) sees that neighbour's surface, so its label names
// that surface, as a person labelling the cloud would (without this, an
// object's boundary pixels carry the table's depth with the object's id).
// Throws InputError when an image does not match the camera.
void add_depth_noise(DepthImage& depth, const CameraIntrinsics& camera, const DepthNoiseOptions& options,
                     std::uint64_t seed, InstanceImage* instances = nullptr);

}  // namespace gopla::geometry

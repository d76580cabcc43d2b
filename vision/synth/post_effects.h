#pragma once
// The renderer's image-space stages after shading (Renderer::Render), on an 8-bit BGR frame:
// lens softness, linear motion blur, sensor noise, and black outside the lens' image circle.
// Fixed point or fixed-order float: the same input gives the same bytes.
#include <opencv2/core/mat.hpp>

#include "vision/camera/undistortion_lut.h"
#include "vision/synth/illumination.h"

namespace sv::vision {

// Separable 3-tap blur [w, 1 - 2w, w] with w = exp(-1 / (2 sigma^2)) (sigma in px; <= 0: none).
void SoftenInPlace(cv::Mat& img, double sigma);
// Linear motion blur: the average of the image shifted along a segment of length_px (< 1: none)
// at angle (rad, 0 = along +u), bilinear.
void MotionBlurInPlace(cv::Mat& img, float length_px, float angle);
// Sensor noise: read noise plus shot noise (Illumination::noise_sigma, noise_shot) and the black
// level; the per-frame stream from Illumination::noise_seed.
void AddNoiseInPlace(cv::Mat& img, const Illumination& il);
// Sets the pixels the table marks invalid (outside the image circle) to black.
void BlackOutsideImageCircle(cv::Mat& img, const UndistortionLut& lut);

}  // namespace sv::vision

// Offscreen renderer of a Scene for the simulated cameras: OSMesa (software, llvmpipe), no X,
// no GPU (ROS-free).
//
// Camera model: OpenCV's pinhole model, exactly. A point (X, Y, Z) in the camera's REP-103
// optical frame (z forward, x right, y down) appears at pixel coordinates
//   u = fx X / Z + cx,   v = fy Y / Z + cy,
// where pixel (column i, row j) of the image has its centre at (u, v) = (i, j). So a
// camera_info with K = [fx 0 cx; 0 fy cy; 0 0 1] describes the images, and the right camera
// of a stereo pair of baseline b (its optical frame b along the left's x axis) has
// P = [fx 0 cx -fx*b; 0 fy cy 0; 0 0 1 0]. No lens distortion, no anti-aliasing: a pixel
// shows the surface at its centre.
//
// Shading: colours and lighting are linear RGB (Scene), textures are sRGB PNGs (decoded to
// linear before filtering); a face shows base * (ambient + sun_color * max(0, n . -sun_dir)),
// base being its texture composited by the texture's alpha over the box colour (the plain
// colour without a texture). The image is sRGB-encoded RGB8, like a camera's. Where nothing
// is drawn the image shows the sky colour.
//
// Textures: on a face whose plane is vertical (or nearly) the texture stands upright (its top
// row up) and reads left to right seen from outside the box; on horizontal faces its top
// points along the box axis closest to world +y (north). With texture_tile > 0 the texture
// repeats every texture_tile metres horizontally and texture_tile * rows / cols vertically
// (square texels), from the face's bottom-left corner; with 0 one copy covers the face.
// Textures are mip-mapped (trilinear).
//
// The scene is static between setScene calls: geometry and lighting are uploaded once.
// A Renderer owns an OSMesa context that it makes current in each call; use one Renderer
// from one thread at a time.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>

#include "ode_humanoid_sim/scene.h"

namespace ode_humanoid_sim {

struct PinholeCamera {
  int width = 0, height = 0;   // pixels
  double fx = 0, fy = 0;       // focal lengths, pixels
  double cx = 0, cy = 0;       // principal point, pixels (OpenCV: pixel centres at integers)
  double near = 0.05, far = 60;  // m, clipping distances along the optical axis

  // Square pixels, principal point at the image centre ((width-1)/2, (height-1)/2), and
  // hfov_rad between the left edge of the first column and the right edge of the last.
  static PinholeCamera fromHorizontalFov(int width, int height, double hfov_rad);

  // The pinhole projection (u, v) of a point of the optical frame with Z > 0.
  Eigen::Vector2d project(const Eigen::Vector3d& point_in_optical) const;
};

class Renderer {
 public:
  // An offscreen RGB framebuffer of width x height. Throws std::runtime_error if OSMesa
  // cannot create a context, std::invalid_argument on a non-positive size.
  Renderer(int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  int width() const;
  int height() const;

  // Uploads the boxes (as triangles with their lighting) and their textures, once; replaces
  // any previous scene. Throws std::runtime_error naming the box if a texture cannot be read.
  void setScene(const Scene& scene);

  // Draws the scene seen by `camera` whose optical frame has pose `optical_frame_in_world`,
  // into rgb_out: width * height * 3 bytes, RGB, row-major, top row first. The camera must
  // have the renderer's size, fx, fy > 0 and 0 < near < far (std::invalid_argument
  // otherwise). No allocation.
  void render(const Eigen::Isometry3d& optical_frame_in_world, const PinholeCamera& camera,
              uint8_t* rgb_out);

  // Boxes and triangles of the current scene.
  std::size_t boxCount() const;
  std::size_t triangleCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The OpenGL clip-space projection (column vectors, acting on optical-frame points) that
// realises `camera` with window row y = image row v (so that GL's first row is the image's
// top row): x_ndc = (2 (u + 0.5) / width) - 1, y_ndc = (2 (v + 0.5) / height) - 1, and
// depth near -> -1, far -> +1.
Eigen::Matrix4d glProjection(const PinholeCamera& camera);

}  // namespace ode_humanoid_sim

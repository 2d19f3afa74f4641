// What the operator has seen of the world: the substrate and the objects as
// they were last imaged, and how old each region of that picture is
// (docs/imaging.md, "Local rescans"). A push changes the world, not the
// picture: the region it touched goes stale until a rescan images it again.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "telenano/imaging/world_image.hpp"
#include "telenano/objects/detect.hpp"
#include "telenano/objects/scene.hpp"
#include "telenano/surface/height_map.hpp"

namespace telenano::imaging {

// What a rescan changed in the picture.
struct RescanUpdate {
  std::size_t detected = 0;       // spheres found in the image
  std::size_t moved = 0;          // known spheres found again, elsewhere by more than a pixel
  std::size_t appeared = 0;       // spheres found where none was known
  std::size_t vanished = 0;       // known spheres in the window no longer found
  double largest_move = 0.0;      // [m]
  std::size_t untracked = 0;      // image pixels where the tip had lost the surface, not taken
  std::size_t rods_found = 0;     // known rods found again, and pieces of them
  std::size_t rods_moved = 0;     // known rods found again, an end elsewhere by more than a pixel
  std::size_t rods_vanished = 0;  // known rods in the window no longer found
};

struct PictureParameters {
  std::size_t age_cells = 32;     // the age grid's cells along the longer side [-], >= 1
  std::string material = "gold";  // for a sphere found where none was known
  // A sphere found within this many radii of a known one, and of a radius
  // within half of its, can be that one [-]; the closest pairs are taken
  // first. A push moves a sphere by up to a few hundred nm between rescans
  // (push-particle: 300 nm, 12 radii).
  double match_radii = 20.0;
  // Grains lower than this are not spheres [m]: a 2 nm nanoparticle, the
  // smallest the paper's systems push, is 2 nm high; below it lie the z
  // loop's residues where a line lands again after parachuting.
  double min_height = 1.5e-9;
};

class Picture {
 public:
  // The picture at the start, all imaged at t0 [s]: the substrate the
  // session started from and the scene resting on it (frame S [m]).
  // Throws InvalidParameter for an invalid map or age_cells 0.
  Picture(const surface::HeightMap& substrate, const objects::Scene& scene, double t0, const PictureParameters& p = {});

  const surface::HeightMap& substrate() const noexcept { return substrate_; }
  const objects::Scene& scene() const noexcept { return scene_; }
  // Counts every change of substrate() or scene() (a view redraws then).
  std::size_t version() const noexcept { return version_; }

  // The age grid: cells_x x cells_y cells over the scan, row 0 at the top
  // like the maps. imaged_at(): when the cell was last imaged [s];
  // stale(): the world changed there since.
  std::size_t cells_x() const noexcept { return cells_x_; }
  std::size_t cells_y() const noexcept { return cells_y_; }
  double imaged_at(std::size_t row, std::size_t col) const noexcept { return imaged_[row * cells_x_ + col]; }
  bool stale(std::size_t row, std::size_t col) const noexcept { return changed_[row * cells_x_ + col] != 0; }
  // The cell over a point of S [m] (clamped to the scan).
  std::pair<std::size_t, std::size_t> cell_of(double x, double y) const noexcept;

  // The world changed within the box [x0, x1] x [y0, y1] of S [m]
  // (an object moved, a dent was made): those cells go stale.
  void mark_changed(double x0, double y0, double x1, double y1);

  // A rescan of `window` (frame S, as the stage saw it) at t [s]: `height`
  // is its height image (the z sensor's trace), window-sized. Its particles
  // are found (objects/detect.hpp) and become the window's spheres; the
  // image without them becomes the window's substrate; its cells are new.
  // A long grain near a known rod (a rigid one, or a chain of joined
  // segments) in the window is that rod, moved or turned (the closest
  // first; a chain's segments in equal parts of the grain's axis), or a
  // piece of it (the others); rods are not made where none was known. The
  // rods' grains are not taken for spheres. `tracked` (optional, one flag per
  // pixel, runtime::rescan_height's) marks where a line followed the
  // surface; elsewhere the picture keeps its substrate, spheres and ages.
  // Throws InvalidParameter naming "rescan" when the image is not the
  // window's, leaves the scan, or the flags are not one per pixel.
  RescanUpdate apply_rescan(const surface::HeightMap& height, const ScanWindow& window, double t,
                            const std::vector<std::uint8_t>* tracked = nullptr);

 private:
  void refind_rods(const surface::HeightMap& image, const objects::Detection& d, const ScanWindow& w, double pixel,
                   const std::function<bool(double, double)>& followed, RescanUpdate& u);

  PictureParameters p_;
  surface::HeightMap substrate_;
  objects::Scene scene_;
  std::size_t cells_x_ = 1, cells_y_ = 1;
  std::vector<double> imaged_;
  std::vector<unsigned char> changed_;
  std::size_t version_ = 0;
};

}  // namespace telenano::imaging

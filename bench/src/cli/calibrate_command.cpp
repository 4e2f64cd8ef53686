// `swimbench calibrate intrinsics|tank`: the two calibration steps of the tank operator guide,
// writing the calibration file of formats.md (OpenCV FileStorage).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/imaging_commands.hpp"
#include "swimbench/bench/plant/plant_config.hpp"
#include "swimbench/vision/board_calibration.hpp"
#include "swimbench/vision/calibration_views.hpp"

namespace swimbench::bench {
namespace {

namespace vis = swimbench::vision;

struct IntrinsicsOptions {
  std::vector<std::string> images;
  std::string board, out;
};

struct TankOptions {
  std::string image, markers, points, calib, out;
};

struct ViewsOptions {
  std::string plant, board = "chessboard:9x6:0.025", out;
  int views = 12;
};

// What an operator photographs, drawn by a simulated plant's own camera (lens, tilt, noise): the
// board views for `calibrate intrinsics` and the marker floor (with its layout) for `calibrate
// tank`, so the simulated robot is calibrated the way the tank is.
int run_views(const ViewsOptions& o) {
  namespace fs = std::filesystem;
  vis::BoardSpec spec;
  PlantSetup plant;
  try {
    spec = vis::parse_board_spec(o.board);
    plant = read_plant_config(o.plant);
  } catch (const std::exception& e) {
    std::cerr << "swimbench calibrate views: " << e.what() << "\n";
    return 2;
  }
  const CameraConfig& cam = plant.camera;
  const vis::CameraCalibration camera =
      vis::lens_camera(cam.width, cam.height, cam.pixels_per_metre, cam.lens);
  const vis::ViewNoise noise{cam.noise, plant.seed};
  fs::create_directories(o.out);
  std::string names;
  const std::vector<cv::Mat> views = vis::render_board_views(camera, spec, o.views, noise);
  for (std::size_t i = 0; i < views.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "board-%02zu.png", i);
    if (!cv::imwrite((fs::path(o.out) / name).string(), views[i])) {
      std::cerr << "swimbench calibrate views: cannot write " << o.out << "/" << name << "\n";
      return 1;
    }
    names += " " + (fs::path(o.out) / name).string();
  }
  const vis::MarkerLayout layout = vis::tank_marker_layout(camera);
  nlohmann::json j = {{"dictionary", layout.dictionary}, {"markers", nlohmann::json::array()}};
  for (const auto& m : layout.markers)
    j["markers"].push_back({{"id", m.id}, {"centre", {m.centre.x, m.centre.y}}, {"size", m.size}});
  const fs::path floor = fs::path(o.out) / "tank-floor.png",
                 markers = fs::path(o.out) / "markers.json";
  std::ofstream(markers) << j.dump(2) << "\n";
  if (!cv::imwrite(floor.string(), vis::render_tank_floor(camera, layout, noise))) {
    std::cerr << "swimbench calibrate views: cannot write " << floor.string() << "\n";
    return 1;
  }
  const std::string cal = (fs::path(o.out) / "calibration.yaml").string();
  std::cout << "wrote " << views.size() << " board views, " << floor.string() << " and "
            << markers.string() << "\ncalibrate with:\n  swimbench calibrate intrinsics" << names
            << " --board " << o.board << " --out " << cal << "\n  swimbench calibrate tank "
            << floor.string() << " --markers " << markers.string() << " --calib " << cal
            << " --out " << cal << "\n";
  return 0;
}

int run_intrinsics(const IntrinsicsOptions& o) {
  vis::BoardSpec spec;
  try {
    spec = vis::parse_board_spec(o.board);
  } catch (const std::invalid_argument& e) {
    std::cerr << "swimbench calibrate intrinsics: " << e.what() << "\n";
    return 2;
  }
  vis::IntrinsicsResult r;
  try {
    r = vis::calibrate_intrinsics(o.images, spec);
  } catch (const std::exception& e) {
    std::cerr << "swimbench calibrate intrinsics: " << e.what() << "\n";
    return 1;
  }
  for (const auto& why : r.rejected) std::cerr << "  skipped " << why << "\n";
  vis::write_calibration(o.out, r.calibration);
  const auto& k = r.calibration.camera_matrix;
  std::cout << "views used " << r.views_used << " of " << o.images.size() << ", reprojection error "
            << r.rms_px << " px\nfx " << k(0, 0) << " fy " << k(1, 1) << " cx " << k(0, 2) << " cy "
            << k(1, 2) << "\nwrote " << o.out
            << " (tank_homography is the identity until `calibrate tank`)\n";
  return 0;
}

int run_tank(const TankOptions& o) {
  vis::CameraCalibration intrinsics;
  const cv::Mat image = o.image.empty() ? cv::Mat() : cv::imread(o.image, cv::IMREAD_GRAYSCALE);
  if (!o.image.empty() && image.empty()) {
    std::cerr << "swimbench calibrate tank: cannot read " << o.image << "\n";
    return 2;
  }
  if (!o.calib.empty()) {
    intrinsics = vis::read_calibration(o.calib);
  } else if (!image.empty()) {
    intrinsics.image_width = image.cols;
    intrinsics.image_height = image.rows;
  }
  vis::TankResult r;
  try {
    if (!o.markers.empty()) {
      if (image.empty()) {
        std::cerr << "swimbench calibrate tank: --markers needs the IMAGE of the tank\n";
        return 2;
      }
      r = vis::calibrate_tank(image, intrinsics, vis::read_marker_layout(o.markers));
    } else {
      r = vis::calibrate_tank(intrinsics, vis::read_point_pairs(o.points));
    }
  } catch (const std::exception& e) {
    std::cerr << "swimbench calibrate tank: " << e.what() << "\n";
    return 1;
  }
  if (r.calibration.image_width == 0) {
    std::cerr << "swimbench calibrate tank: give IMAGE or --calib so the image size is known\n";
    return 2;
  }
  vis::write_calibration(o.out, r.calibration);
  std::cout << "points " << r.points;
  if (!r.markers_seen.empty()) std::cout << " (" << r.markers_seen.size() << " markers)";
  std::cout << ", residual " << r.rms_m * 1000 << " mm in the tank plane\nwrote " << o.out << "\n";
  return 0;
}

}  // namespace

void add_calibrate_command(CLI::App& app, int& status) {
  CLI::App* cal = app.add_subcommand("calibrate", imaging_description("calibrate"));
  cal->require_subcommand(1);
  auto io = std::make_shared<IntrinsicsOptions>();
  CLI::App* in =
      cal->add_subcommand("intrinsics", "Camera matrix and lens distortion from board views");
  in->add_option("images", io->images, "views of the board at different angles")
      ->required()
      ->check(CLI::ExistingFile);
  in->add_option("--board", io->board,
                 "chessboard:COLSxROWS:SQUARE or charuco:COLSxROWS:SQUARE:MARKER[:DICT]")
      ->required();
  in->add_option("--out", io->out, "calibration file to write (.yaml or .json)")->required();
  in->callback([io, &status] { status = run_intrinsics(*io); });

  auto to = std::make_shared<TankOptions>();
  CLI::App* tank = cal->add_subcommand(
      "tank", "Homography from the undistorted image to the tank plane in metres");
  tank->add_option("image", to->image, "image of the tank with the markers at the swimming depth")
      ->check(CLI::ExistingFile);
  auto* m = tank->add_option("--markers", to->markers, "ArUco marker layout (JSON)")
                ->check(CLI::ExistingFile);
  auto* p = tank->add_option("--points", to->points, "measured point pairs instead (JSON)")
                ->check(CLI::ExistingFile);
  m->excludes(p);
  tank->add_option("--calib", to->calib,
                   "intrinsics from `calibrate intrinsics` (default: an ideal camera)")
      ->check(CLI::ExistingFile);
  tank->add_option("--out", to->out, "calibration file to write")->required();

  auto vo = std::make_shared<ViewsOptions>();
  CLI::App* views = cal->add_subcommand(
      "views", "Board views and a marker floor through a simulated plant's camera, to calibrate");
  views->add_option("plant", vo->plant, "the plant's YAML (its camera draws the images)")
      ->required()
      ->check(CLI::ExistingFile);
  views->add_option("--board", vo->board, "the board (default chessboard:9x6:0.025)");
  views->add_option("--views", vo->views, "board views (default 12)")->check(CLI::Range(3, 100));
  views->add_option("--out", vo->out, "directory for the images and markers.json")->required();
  views->callback([vo, &status] { status = run_views(*vo); });
  tank->callback([to, m, p, &status] {
    if (m->count() == 0 && p->count() == 0) {
      std::cerr << "swimbench calibrate tank: give --markers FILE (with IMAGE) or --points FILE\n";
      status = 2;
      return;
    }
    try {
      status = run_tank(*to);
    } catch (const vis::CalibrationError& e) {
      std::cerr << "swimbench calibrate tank: " << e.what() << "\n";
      status = 2;
    }
  });
}

}  // namespace swimbench::bench

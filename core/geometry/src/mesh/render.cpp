#include "gopla/geometry/render.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "gopla/kernel/error.hpp"

namespace gopla::geometry {
namespace {

struct Asset {
  RTCScene scene = nullptr;
  std::vector<Eigen::Vector3i> faces;          // for colour interpolation
  std::vector<Eigen::Vector3f> vertex_colour;  // 0..255, empty: uniform
  Eigen::Vector3f colour{200, 200, 200};
};

struct Instance {
  int asset = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::uint16_t id = 0;
  std::string class_name;
  std::optional<Rgb> colour;
  std::optional<PrintPattern> print;
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();         // object -> world, for normals
  Eigen::Affine3f world_to_object = Eigen::Affine3f::Identity();  // where a print is looked up
};

void record_error(void* user, RTCError code, const char* message) {
  auto* last = static_cast<std::string*>(user);
  if (last->empty())
    last->assign("Embree error " + std::to_string(static_cast<int>(code)) + ": " + (message ? message : ""));
}

}  // namespace

struct Renderer::State {
  RTCDevice device = nullptr;
  std::string error;  // first error reported by Embree since the last check
  std::vector<Asset> assets;
  std::vector<Instance> instances;
  RTCScene scene = nullptr;  // the instances
  bool dirty = true;
  int packet_width = 8;  // the widest ray packet the CPU traces natively

  State() {
    device = rtcNewDevice(nullptr);
    if (device == nullptr) throw Error("Embree: cannot create a device");
    rtcSetDeviceErrorFunction(device, record_error, &error);
    packet_width = rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED)  ? 16
                   : rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED) ? 8
                                                                                             : 4;
    if (const char* forced = std::getenv("GOPLA_RENDER_PACKET")) {  // for measurements
      const int n = std::atoi(forced);
      if (n == 4 || n == 8 || n == 16) packet_width = n;
    }
  }
  ~State() {
    if (scene != nullptr) rtcReleaseScene(scene);
    for (Asset& a : assets) rtcReleaseScene(a.scene);
    rtcReleaseDevice(device);
  }
  void check(const char* what) {
    if (!error.empty()) {
      std::string message = std::string(what) + ": " + error;
      error.clear();
      throw Error(message);
    }
  }
};

Renderer::Renderer() : state_(std::make_unique<State>()) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

int Renderer::add_asset(const Mesh& mesh, BvhBuild build) {
  if (mesh.empty()) throw InputError("Renderer::add_asset: the mesh has no triangle");
  const auto nv = static_cast<std::size_t>(mesh.vertices.cols());
  const auto nf = static_cast<std::size_t>(mesh.faces.cols());
  if (mesh.faces.minCoeff() < 0 || static_cast<std::size_t>(mesh.faces.maxCoeff()) >= nv) {
    throw InputError("Renderer::add_asset: a face indexes a vertex out of range");
  }
  RTCDevice device = state_->device;
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), nv));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0,
                                                                 RTC_FORMAT_UINT3, 3 * sizeof(unsigned), nf));
  if (vertices == nullptr || indices == nullptr) {
    rtcReleaseGeometry(geometry);
    state_->check("Renderer::add_asset");
    throw Error("Renderer::add_asset: Embree could not allocate the buffers");
  }
  std::copy_n(mesh.vertices.data(), 3 * nv, vertices);
  for (std::size_t i = 0; i < 3 * nf; ++i) indices[i] = static_cast<unsigned>(mesh.faces.data()[i]);
  rtcCommitGeometry(geometry);

  Asset asset;
  asset.scene = rtcNewScene(device);
  rtcSetSceneBuildQuality(asset.scene,
                          build == BvhBuild::Quality ? RTC_BUILD_QUALITY_HIGH : RTC_BUILD_QUALITY_MEDIUM);
  rtcAttachGeometry(asset.scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(asset.scene);
  asset.colour = mesh.rgb.cast<float>();
  if (mesh.vertex_rgb.cols() == mesh.vertices.cols()) {
    asset.faces.resize(nf);
    for (std::size_t f = 0; f < nf; ++f) asset.faces[f] = mesh.faces.col(static_cast<Eigen::Index>(f));
    asset.vertex_colour.resize(nv);
    for (std::size_t i = 0; i < nv; ++i)
      asset.vertex_colour[i] = mesh.vertex_rgb.col(static_cast<Eigen::Index>(i)).cast<float>();
  }
  state_->assets.push_back(std::move(asset));
  try {
    state_->check("Renderer::add_asset");
  } catch (...) {
    rtcReleaseScene(state_->assets.back().scene);
    state_->assets.pop_back();
    throw;
  }
  return static_cast<int>(state_->assets.size()) - 1;
}

int Renderer::add_instance(int asset, const Eigen::Isometry3d& T_world_object, std::uint16_t id,
                           const std::string& class_name, const std::optional<Rgb>& colour,
                           const std::optional<SurfacePrint>& print) {
  if (asset < 0 || asset >= asset_count()) {
    throw InputError("Renderer::add_instance: no asset " + std::to_string(asset) + " (" +
                     std::to_string(asset_count()) + " added)");
  }
  if (id == 0) throw InputError("Renderer::add_instance: instance id 0 is reserved for 'no instance'");
  Instance instance;
  instance.asset = asset;
  instance.id = id;
  instance.class_name = class_name;
  instance.colour = colour;
  if (print) instance.print = PrintPattern::from(*print);
  state_->instances.push_back(std::move(instance));
  const int handle = static_cast<int>(state_->instances.size()) - 1;
  set_pose(handle, T_world_object);
  return handle;
}

void Renderer::set_pose(int instance, const Eigen::Isometry3d& T_world_object) {
  if (instance < 0 || instance >= instance_count()) {
    throw InputError("Renderer::set_pose: no instance " + std::to_string(instance));
  }
  Instance& in = state_->instances[static_cast<std::size_t>(instance)];
  in.pose = T_world_object;
  in.rotation = T_world_object.rotation().cast<float>();
  in.world_to_object = T_world_object.inverse().cast<float>();
  state_->dirty = true;
}

void Renderer::clear_instances() {
  state_->instances.clear();
  state_->dirty = true;
}

void Renderer::clear_assets() {
  clear_instances();
  if (state_->scene != nullptr) rtcReleaseScene(state_->scene);  // it instances the assets
  state_->scene = nullptr;
  for (Asset& a : state_->assets) rtcReleaseScene(a.scene);
  state_->assets.clear();
}

int Renderer::asset_count() const {
  return static_cast<int>(state_->assets.size());
}
int Renderer::instance_count() const {
  return static_cast<int>(state_->instances.size());
}

void Renderer::commit() {
  State& s = *state_;
  // The top level over a dozen instances builds in microseconds: rebuilt from scratch.
  if (s.scene != nullptr) rtcReleaseScene(s.scene);
  s.scene = rtcNewScene(s.device);
  rtcSetSceneBuildQuality(s.scene, RTC_BUILD_QUALITY_LOW);
  for (std::size_t i = 0; i < s.instances.size(); ++i) {
    const Instance& in = s.instances[i];
    RTCGeometry geometry = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(geometry, s.assets[static_cast<std::size_t>(in.asset)].scene);
    const Eigen::Matrix<float, 3, 4> xfm = in.pose.matrix().topRows<3>().cast<float>();  // column-major
    rtcSetGeometryTransform(geometry, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm.data());
    rtcCommitGeometry(geometry);
    rtcAttachGeometryByID(s.scene, geometry, static_cast<unsigned>(i));
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(s.scene);
  s.check("Renderer::commit");
  s.dirty = false;
}

namespace {

template <int N>
void intersect(const int* valid, RTCScene scene, RTCIntersectContext* context, RTCRayHitNt<N>* rays) {
  if constexpr (N == 16) {
    rtcIntersect16(valid, scene, context, reinterpret_cast<RTCRayHit16*>(rays));
  } else if constexpr (N == 8) {
    rtcIntersect8(valid, scene, context, reinterpret_cast<RTCRayHit8*>(rays));
  } else {
    static_assert(N == 4);
    rtcIntersect4(valid, scene, context, reinterpret_cast<RTCRayHit4*>(rays));
  }
}

template <typename T>
void shape(Image<T>& image, int width, int height, int channels, bool wanted) {
  if (!wanted) {
    image = Image<T>();
    return;
  }
  image.width = width;
  image.height = height;
  image.channels = channels;
  image.data.resize(static_cast<std::size_t>(width) * height * channels);  // every pixel is written
}

// What one render needs, shared read-only by the threads.
struct RenderJob {
  RTCScene scene;
  const std::vector<Asset>* assets;
  const std::vector<Instance>* instances;
  const RenderOptions* options;
  Frame* frame;
  float r[9];  // T_world_camera rotation, row-major
  float origin[3];
  const float* column_x;  // (u - cx) / fx per column
  const float* row_y;     // (v - cy) / fy per row
  float tfar;
  float inv_scale;
  bool headlight;         // the light at the camera (no light_direction)
  Eigen::Vector3f light;  // towards the light, world frame, unit
};

// Rays through pixel centres (u, v) with direction (x, y, 1) in the camera
// frame, so that the hit distance is the depth along the optical axis; traced
// in coherent packets of N rays over 4 x (N / 4) pixel tiles.
template <int N>
void trace_tiles(const RenderJob& job, int first_tile_row, int tile_row_step) {
  constexpr int kTileW = 4, kTileH = N / 4;
  Frame& frame = *job.frame;
  const RenderOptions& options = *job.options;
  const int width = frame.camera.width, height = frame.camera.height;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) RTCRayHitNt<N> rh;
  alignas(64) int valid[N];
  float dir[3][N];
  for (int tv = first_tile_row; tv * kTileH < height; tv += tile_row_step) {
    for (int tu = 0; tu * kTileW < width; ++tu) {
      for (int k = 0; k < N; ++k) {
        const int u = tu * kTileW + k % kTileW, v = tv * kTileH + k / kTileW;
        valid[k] = (u < width && v < height) ? -1 : 0;
        const float x = job.column_x[std::min(u, width - 1)], y = job.row_y[std::min(v, height - 1)];
        for (int c = 0; c < 3; ++c) dir[c][k] = job.r[3 * c] * x + job.r[3 * c + 1] * y + job.r[3 * c + 2];
        rh.ray.org_x[k] = job.origin[0];
        rh.ray.org_y[k] = job.origin[1];
        rh.ray.org_z[k] = job.origin[2];
        rh.ray.dir_x[k] = dir[0][k];
        rh.ray.dir_y[k] = dir[1][k];
        rh.ray.dir_z[k] = dir[2][k];
        rh.ray.tnear[k] = 0.0f;
        rh.ray.tfar[k] = job.tfar;
        rh.ray.time[k] = 0.0f;
        rh.ray.mask[k] = 0xFFFFFFFFu;
        rh.ray.id[k] = static_cast<unsigned>(k);
        rh.ray.flags[k] = 0;
        rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
      }
      intersect<N>(valid, job.scene, &context, &rh);
      for (int k = 0; k < N; ++k) {
        if (valid[k] == 0) continue;
        const int u = tu * kTileW + k % kTileW, v = tv * kTileH + k / kTileW;
        const std::size_t pixel = static_cast<std::size_t>(v) * width + u;
        if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) {
          if (options.depth) frame.depth.data[pixel] = 0;
          if (options.instances) frame.instances.data[pixel] = 0;
          if (options.rgb) {
            for (int c = 0; c < 3; ++c) frame.rgb.data[3 * pixel + c] = options.background[c];
          }
          continue;
        }
        const Instance& in = (*job.instances)[rh.hit.instID[0][k]];
        if (options.depth) {
          const float units = rh.ray.tfar[k] * job.inv_scale + 0.5f;  // rounded (t > 0)
          frame.depth.data[pixel] = units >= 1.0f && units < 65535.5f ? static_cast<std::uint16_t>(units) : 0;
        }
        if (options.instances) frame.instances.data[pixel] = in.id;
        if (!options.rgb) continue;
        const Asset& asset = (*job.assets)[static_cast<std::size_t>(in.asset)];
        Eigen::Vector3f colour;
        if (in.colour) {
          colour = in.colour->cast<float>();
        } else if (!asset.vertex_colour.empty()) {
          const Eigen::Vector3i& f = asset.faces[rh.hit.primID[k]];
          const float b1 = rh.hit.u[k], b2 = rh.hit.v[k];
          colour = (1 - b1 - b2) * asset.vertex_colour[f[0]] + b1 * asset.vertex_colour[f[1]] +
                   b2 * asset.vertex_colour[f[2]];
        } else {
          colour = asset.colour;
        }
        if (in.print) {
          const Eigen::Vector3f hit = Eigen::Vector3f(job.origin[0], job.origin[1], job.origin[2]) +
                                      rh.ray.tfar[k] * Eigen::Vector3f(dir[0][k], dir[1][k], dir[2][k]);
          colour = in.print->colour_at(in.world_to_object * hit, colour);
        }
        // Embree reports the normal in the instanced object's frame.
        const Eigen::Vector3f n =
            in.rotation * Eigen::Vector3f(rh.hit.Ng_x[k], rh.hit.Ng_y[k], rh.hit.Ng_z[k]);
        const Eigen::Vector3f d(dir[0][k], dir[1][k], dir[2][k]);
        const float norms2 = n.squaredNorm() * d.squaredNorm();
        Eigen::Vector3f shaded;
        if (job.headlight && options.specular == 0) {
          const float cosine = norms2 > 0 ? std::abs(n.dot(d)) / std::sqrt(norms2) : 1.0f;
          shaded = colour * (options.ambient + options.diffuse * cosine);
        } else {
          // The normal turned towards the viewer; light and view unit vectors.
          const Eigen::Vector3f view =
              norms2 > 0 ? Eigen::Vector3f(-d.normalized()) : Eigen::Vector3f::UnitZ();
          Eigen::Vector3f normal = norms2 > 0 ? Eigen::Vector3f(n.normalized()) : view;
          if (normal.dot(view) < 0) normal = -normal;
          const Eigen::Vector3f light = job.headlight ? view : job.light;
          const float cosine = std::max(0.0f, normal.dot(light));
          float highlight = 0;
          if (options.specular > 0 && cosine > 0) {
            const Eigen::Vector3f half = (light + view).normalized();
            highlight = options.specular * std::pow(std::max(0.0f, normal.dot(half)), options.shininess);
          }
          shaded = colour * (options.ambient + options.diffuse * cosine) +
                   Eigen::Vector3f::Constant(255.0f * highlight);
        }
        shaded = shaded.cwiseProduct(options.illuminant);
        for (int c = 0; c < 3; ++c) {
          frame.rgb.data[3 * pixel + c] =
              static_cast<std::uint8_t>(std::clamp(shaded[c] + 0.5f, 0.0f, 255.0f));
        }
      }
    }
  }
}

}  // namespace

Frame Renderer::render(const CameraIntrinsics& camera, const Eigen::Isometry3d& T_world_camera,
                       const RenderOptions& options) {
  Frame frame;
  render_into(frame, camera, T_world_camera, options);
  return frame;
}

void Renderer::render_into(Frame& frame, const CameraIntrinsics& camera,
                           const Eigen::Isometry3d& T_world_camera, const RenderOptions& options) {
  if (!camera.valid()) throw InputError("Renderer::render: invalid camera intrinsics");
  if (!(camera.depth_scale > 0)) throw InputError("Renderer::render: the depth scale must be positive");
  if (state_->dirty || state_->scene == nullptr) commit();
  const State& s = *state_;

  frame.camera = camera;
  frame.T_world_camera = T_world_camera;
  shape(frame.rgb, camera.width, camera.height, 3, options.rgb);
  shape(frame.depth, camera.width, camera.height, 1, options.depth);
  shape(frame.instances, camera.width, camera.height, 1, options.instances);
  frame.classes.clear();
  for (const Instance& in : s.instances) {
    if (!in.class_name.empty()) frame.classes[in.id] = in.class_name;
  }

  RenderJob job{};
  job.scene = s.scene;
  job.assets = &s.assets;
  job.instances = &s.instances;
  job.options = &options;
  job.frame = &frame;
  const Eigen::Matrix3d R = T_world_camera.rotation();
  job.headlight = !options.light_direction || options.light_direction->squaredNorm() == 0;
  if (!job.headlight) job.light = (R.cast<float>() * *options.light_direction).normalized();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) job.r[3 * i + j] = static_cast<float>(R(i, j));
    job.origin[i] = static_cast<float>(T_world_camera.translation()[i]);
  }
  std::vector<float> column_x(static_cast<std::size_t>(camera.width));
  std::vector<float> row_y(static_cast<std::size_t>(camera.height));
  for (int u = 0; u < camera.width; ++u)
    column_x[static_cast<std::size_t>(u)] = static_cast<float>((u - camera.cx) / camera.fx);
  for (int v = 0; v < camera.height; ++v)
    row_y[static_cast<std::size_t>(v)] = static_cast<float>((v - camera.cy) / camera.fy);
  job.column_x = column_x.data();
  job.row_y = row_y.data();
  job.tfar = static_cast<float>(options.max_depth);
  job.inv_scale = static_cast<float>(1.0 / camera.depth_scale);

  auto trace = [&job, width = s.packet_width](int first, int step) {
    if (width == 16) {
      trace_tiles<16>(job, first, step);
    } else if (width == 8) {
      trace_tiles<8>(job, first, step);
    } else {
      trace_tiles<4>(job, first, step);
    }
  };
  const int threads = std::clamp(options.threads, 1, 64);
  if (threads == 1) {
    trace(0, 1);
    return;
  }
  // Interleaved tile rows balance the load (objects cluster in some rows).
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(trace, t, threads);
  trace(0, threads);
  for (auto& worker : pool) worker.join();
}

}  // namespace gopla::geometry

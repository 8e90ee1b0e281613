#include "foxglove_cdr.hpp"

#include <bit>

namespace helmsman::bridge_service {
namespace {

class CdrWriter {
 public:
  CdrWriter() { bytes_ = {0x00, 0x01, 0x00, 0x00}; }  // CDR_LE encapsulation header

  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void boolean(bool v) { u8(v ? 1 : 0); }
  void u32(std::uint32_t v) { put(v); }
  void i32(std::int32_t v) { put(static_cast<std::uint32_t>(v)); }
  void f64(double v) { put(std::bit_cast<std::uint64_t>(v)); }
  void string(std::string_view s) {
    u32(static_cast<std::uint32_t>(s.size() + 1));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    u8(0);
  }
  void count(std::size_t n) { u32(static_cast<std::uint32_t>(n)); }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  template <class T>
  void put(T v) {                                // little-endian whatever the host's order
    const std::size_t body = bytes_.size() - 4;  // alignment counts from the body's start
    bytes_.resize(bytes_.size() + (sizeof(T) - body % sizeof(T)) % sizeof(T), 0);
    for (std::size_t i = 0; i < sizeof(T); ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t> bytes_;
};

void time(CdrWriter& w, std::int64_t stamp_ns) {
  const std::int64_t ns = stamp_ns < 0 ? 0 : stamp_ns;
  w.u32(static_cast<std::uint32_t>(ns / 1'000'000'000));
  w.u32(static_cast<std::uint32_t>(ns % 1'000'000'000));
}

void vector3(CdrWriter& w, const foxglove::Vector3& v) {
  w.f64(v.x);
  w.f64(v.y);
  w.f64(v.z);
}

void pose(CdrWriter& w, const foxglove::Pose& p) {
  vector3(w, p.position);
  w.f64(p.orientation.x);
  w.f64(p.orientation.y);
  w.f64(p.orientation.z);
  w.f64(p.orientation.w);
}

void color(CdrWriter& w, const foxglove::Color& c) {
  w.f64(c.r);
  w.f64(c.g);
  w.f64(c.b);
  w.f64(c.a);
}

void cube(CdrWriter& w, const foxglove::Cube& c) {
  pose(w, c.pose);
  vector3(w, c.size);
  color(w, c.color);
}

void line(CdrWriter& w, const foxglove::Line& l) {
  w.u32(static_cast<std::uint32_t>(l.type));
  pose(w, l.pose);
  w.f64(l.thickness);
  w.boolean(l.scale_invariant);
  w.count(l.points.size());
  for (const auto& p : l.points) vector3(w, p);  // Point3: x, y, z
  color(w, l.color);
  w.count(0);  // colors: one colour for the whole line
  w.count(0);  // indices: the points in order
}

void text(CdrWriter& w, const foxglove::Text& t) {
  pose(w, t.pose);
  w.boolean(t.billboard);
  w.f64(t.font_size);
  w.boolean(t.scale_invariant);
  color(w, t.color);
  w.string(t.text);
}

template <class T, class F>
void sequence(CdrWriter& w, const std::vector<T>& items, F write) {
  w.count(items.size());
  for (const auto& item : items) write(w, item);
}

void entity(CdrWriter& w, const foxglove::Entity& e) {
  time(w, e.stamp_ns);
  w.string(e.frame_id);
  w.string(e.id);
  w.i32(0);  // lifetime: 0 s 0 ns, until replaced
  w.u32(0);
  w.boolean(false);  // frame_locked
  w.count(0);        // metadata
  w.count(0);        // arrows
  sequence(w, e.cubes, cube);
  w.count(0);  // spheres
  w.count(0);  // cylinders
  sequence(w, e.lines, line);
  w.count(0);  // triangles
  sequence(w, e.texts, text);
  w.count(0);  // models
}

}  // namespace

std::vector<std::uint8_t> encode(const foxglove::SceneUpdate& update) {
  CdrWriter w;
  w.count(1);  // deletions: everything older, then this update's entities
  time(w, update.stamp_ns);
  w.u32(1);  // SceneEntityDeletionType ALL
  w.string("");
  sequence(w, update.entities, entity);
  return w.take();
}

std::vector<std::uint8_t> encode(const foxglove::LocationFix& fix) {
  CdrWriter w;
  time(w, fix.stamp_ns);
  w.string(fix.frame_id);
  w.f64(fix.latitude_deg);
  w.f64(fix.longitude_deg);
  w.f64(fix.altitude_m);
  for (int i = 0; i < 9; ++i) w.f64(i % 4 == 0 ? fix.position_variance_m2 : 0.0);
  w.u32(2);  // PositionCovarianceType DIAGONAL_KNOWN
  w.f64(fix.heading_rad);
  vector3(w, fix.velocity);
  color(w, {0.10, 0.45, 0.95, 1.0});
  w.count(0);  // metadata
  return w.take();
}

}  // namespace helmsman::bridge_service

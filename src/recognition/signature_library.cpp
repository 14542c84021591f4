#include "fleet_mapping/recognition/signature_library.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace fleet_mapping {
namespace recognition {
namespace fsys = std::filesystem;
namespace {

constexpr const char* kHeader = "# fleet_mapping VFH signature, 308 bins";

bool validName(const std::string& n) {
  if (n.empty() || n[0] == '.' || n.size() > 64) return false;
  return std::all_of(n.begin(), n.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'; });
}

// The header, 308 bins, then optionally "size <metres>".
bool readView(const fsys::path& file, Signature& vfh, double& size, std::string& why) {
  std::ifstream in(file);
  std::string header;
  if (!std::getline(in, header) || header != kHeader) return why = "not a signature file (header)", false;
  double sum = 0.0;
  for (int k = 0; k < kVfhBins; ++k) {
    if (!(in >> vfh[k]) || !std::isfinite(vfh[k]) || vfh[k] < 0.0f) return why = "bin " + std::to_string(k) + " missing or bad", false;
    sum += vfh[k];
  }
  std::string extra;
  if (in >> extra && (extra != "size" || !(in >> size) || !std::isfinite(size) || size < 0.0))
    return why = "more than 308 numbers, or a bad size line", false;
  if (in >> extra) return why = "text after the size line", false;
  if (std::abs(sum - 1.0) > 1e-3) return why = "bins do not sum to 1", false;
  return true;
}

}  // namespace

SignatureLibrary::SignatureLibrary(std::string root) : root_(std::move(root)) {
  std::error_code ec;
  fsys::create_directories(root_, ec);
  if (ec) problems_.push_back(root_ + ": " + ec.message());
  for (const auto& dir : fsys::directory_iterator(root_, ec)) {
    if (!dir.is_directory() || !validName(dir.path().filename().string())) continue;
    for (const auto& f : fsys::directory_iterator(dir.path(), ec)) {
      if (f.path().extension() != ".vfh") continue;
      View v{dir.path().filename().string(), f.path().string(), {}};
      std::string why;
      if (readView(f.path(), v.vfh, v.size, why)) views_.push_back(v);
      else problems_.push_back(f.path().string() + ": " + why);
    }
  }
  std::sort(views_.begin(), views_.end(), [](const View& a, const View& b) { return a.file < b.file; });
  updateThreshold();
}

bool SignatureLibrary::add(const std::string& object, const Signature& vfh, double size, std::string& why) {
  if (!std::isfinite(size) || size < 0.0) return why = "bad view size", false;
  if (!validName(object)) return why = "bad object name '" + object + "' (letters, digits, _ - . only)", false;
  const fsys::path dir = fsys::path(root_) / object;
  std::error_code ec;
  fsys::create_directories(dir, ec);
  if (ec) return why = dir.string() + ": " + ec.message(), false;
  const auto stamp = std::chrono::system_clock::now().time_since_epoch().count();
  const fsys::path file = dir / ("view_" + std::to_string(stamp) + ".vfh"), tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << kHeader << "\n";
    out.precision(9);
    for (float b : vfh) out << b << "\n";
    if (size > 0.0) out << "size " << size << "\n";
    if (!out.flush()) return fsys::remove(tmp, ec), why = "cannot write " + tmp.string(), false;
  }
  fsys::rename(tmp, file, ec);
  if (ec) return fsys::remove(tmp, ec), why = "cannot rename into " + file.string(), false;
  views_.push_back({object, file.string(), vfh, size});
  updateThreshold();
  return true;
}

bool SignatureLibrary::remove(const std::string& object, std::string& why) {
  if (!validName(object)) return why = "bad object name '" + object + "'", false;
  const fsys::path dir = fsys::path(root_) / object, gone = fsys::path(root_) / ("." + object + ".removing");
  std::error_code ec;
  if (!fsys::exists(dir)) return why = "no object '" + object + "'", false;
  fsys::rename(dir, gone, ec);  // it vanishes at once; the files go after
  if (ec) return why = "cannot remove " + dir.string() + ": " + ec.message(), false;
  fsys::remove_all(gone, ec);
  views_.erase(std::remove_if(views_.begin(), views_.end(), [&](const View& v) { return v.object == object; }), views_.end());
  updateThreshold();
  return true;
}

Match SignatureLibrary::match(const Signature& vfh, double size) const { return matchViews(views_, vfh, threshold_, size); }

bool similarSize(double a, double b) {
  return a <= 0.0 || b <= 0.0 || std::max(a, b) <= SignatureLibrary::kMaxSizeRatio * std::min(a, b);
}

Match matchViews(const std::vector<View>& views, const Signature& vfh, double threshold, double size) {
  Match m;
  m.threshold = threshold;
  for (const View& v : views) {  // a few hundred views: a linear scan is faster than building an index
    if (!similarSize(size, v.size)) continue;
    const double d = signatureDistance(vfh, v.vfh);
    if (d < m.distance) m.distance = d, m.object = v.object;
  }
  m.known = !m.object.empty() && m.distance <= threshold;
  m.confidence = m.known ? 1.0 - m.distance / threshold : 0.0;
  return m;
}

std::vector<std::string> SignatureLibrary::objects() const {
  std::set<std::string> names;
  for (const View& v : views_) names.insert(v.object);
  return {names.begin(), names.end()};
}

void SignatureLibrary::updateThreshold() { threshold_ = spacingThreshold(views_); }

double spacingThreshold(const std::vector<View>& views) {
  std::vector<double> spacing;  // each view's distance to the nearest other view of its object
  for (size_t i = 0; i < views.size(); ++i) {
    double best = -1.0;
    for (size_t j = 0; j < views.size(); ++j)
      if (j != i && views[j].object == views[i].object) {
        const double d = signatureDistance(views[i].vfh, views[j].vfh);
        if (best < 0.0 || d < best) best = d;
      }
    if (best >= 0.0) spacing.push_back(best);
  }
  if (spacing.empty()) return SignatureLibrary::kDefaultThreshold;
  std::nth_element(spacing.begin(), spacing.begin() + spacing.size() / 2, spacing.end());
  // A view taken between two recorded ones lies within about half their spacing of one of them; 1.5 spacings
  // leaves three times that for sensor noise and views a little beyond the recorded ones.
  return std::clamp(1.5 * spacing[spacing.size() / 2], SignatureLibrary::kMinThreshold, SignatureLibrary::kMaxThreshold);
}

}  // namespace recognition
}  // namespace fleet_mapping

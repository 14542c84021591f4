#include "fleet_mapping/io/pcd_file.h"

#include <fstream>

#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "fleet_mapping/io/pcd_header.h"

namespace fleet_mapping {
namespace io {

bool loadPcdXyz(const std::string& path, XyzCloud& out, std::string& why) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return why = "cannot open PCD file '" + path + "'", false;
  const std::streamoff size = in.tellg();
  in.seekg(0);
  PcdHeader header;
  if (!readPcdHeader(in, size > 0 ? static_cast<size_t>(size) : 0, header, why)) return why = "'" + path + "': " + why, false;
  int xyz = 0;
  for (size_t i = 0; i < header.fields.size(); ++i)  // PCL's ASCII reader corrupted its heap on a z of COUNT 2
    if (header.fields[i] == "x" || header.fields[i] == "y" || header.fields[i] == "z") {
      if (header.sizes[i] != 4 || header.types[i] != 'F' || header.counts[i] != 1)
        return why = "'" + path + "': field " + header.fields[i] + " is not one float32 (SIZE 4 TYPE F COUNT 1)", false;
      xyz |= 1 << (header.fields[i][0] - 'x');
    }
  if (xyz != 7) return why = "'" + path + "' has no x/y/z fields", false;
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  try {
    if (reader.read(path, blob) < 0) return why = "cannot read PCD file '" + path + "'", false;
  } catch (const std::exception& e) {  // PCL throws on some malformed bodies
    return why = "cannot read PCD file '" + path + "': " + e.what(), false;
  }
  // What PCL read must hold what its conversion copies: x, y, z as single float32 inside each point, and every
  // point's bytes (a short ASCII body or a lying header otherwise overflows fromPCLPointCloud2).
  int has_xyz = 0;
  for (const auto& f : blob.fields)
    for (int i = 0; i < 3; ++i)
      if (f.name == std::string(1, static_cast<char>('x' + i))) {
        if (f.datatype != pcl::PCLPointField::FLOAT32 || f.count != 1 || f.offset + 4 > blob.point_step)
          return why = "'" + path + "': field " + f.name + " is not one float32 inside the point", false;
        has_xyz |= 1 << i;
      }
  if (has_xyz != 7) return why = "'" + path + "' has no x/y/z fields", false;
  if (blob.data.size() < static_cast<size_t>(blob.point_step) * blob.width * blob.height)
    return why = "'" + path + "': " + std::to_string(blob.data.size()) + " bytes of points, the header says " +
                 std::to_string(static_cast<size_t>(blob.point_step) * blob.width * blob.height), false;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(blob, cloud);
  out.width = static_cast<int>(cloud.width);
  out.height = static_cast<int>(cloud.height);
  out.points.resize(cloud.size());
  for (size_t i = 0; i < cloud.size(); ++i) out.points[i] = cloud[i].getVector3fMap();
  return true;
}

}  // namespace io
}  // namespace fleet_mapping

// PCD through PCL's PCLPointCloud2 (dynamic field sets) and pcl::io::savePCDFile / loadPCDFile.
#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <cstring>
#include <filesystem>
#include <unistd.h>

#include "vsing/export/point_cloud.h"
#include "vsing/io/input_error.h"

namespace vsing {

void write_pcd(const std::filesystem::path& file, const PointCloud& cloud, bool binary) {
  pcl::PCLPointCloud2 pc;
  const std::size_t n = cloud.size(), nf = cloud.field_count();
  std::vector<std::string> names = {"x", "y", "z"};
  names.insert(names.end(), cloud.field_names.begin(), cloud.field_names.end());
  for (std::size_t i = 0; i < names.size(); ++i) {
    pcl::PCLPointField f;
    f.name = names[i];
    f.offset = static_cast<std::uint32_t>(4 * i);
    f.datatype = pcl::PCLPointField::FLOAT32;
    f.count = 1;
    pc.fields.push_back(f);
  }
  pc.height = 1;
  pc.width = static_cast<std::uint32_t>(n);
  pc.point_step = static_cast<std::uint32_t>(4 * names.size());
  pc.row_step = pc.point_step * pc.width;
  pc.is_dense = false;  // invalid samples carry NaN fields
  pc.data.resize(static_cast<std::size_t>(pc.row_step));
  for (std::size_t i = 0; i < n; ++i) {
    std::uint8_t* dst = pc.data.data() + i * pc.point_step;
    std::memcpy(dst, &cloud.xyz[3 * i], 12);
    if (nf) std::memcpy(dst + 12, &cloud.fields[nf * i], 4 * nf);
  }
  const std::string tmp = file.string() + ".tmp-" + std::to_string(::getpid());
  pcl::PCDWriter w;
  const int rc = w.write(tmp, pc, Eigen::Vector4f::Zero(), Eigen::Quaternionf::Identity(), binary);
  if (rc != 0) {
    std::filesystem::remove(tmp);
    throw Error("PCL could not write '" + file.string() + "'");
  }
  std::filesystem::rename(tmp, file);
}

PointCloud read_pcd(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw InputError(file.string(), 0, "", "no such file");
  pcl::PCLPointCloud2 pc;
  pcl::PCDReader r;
  if (r.read(file.string(), pc) != 0) throw InputError(file.string(), 0, "", "PCL could not read the PCD file");
  PointCloud c;
  int ix = -1, iy = -1, iz = -1;
  std::vector<int> fidx;
  for (std::size_t i = 0; i < pc.fields.size(); ++i) {
    const auto& f = pc.fields[i];
    if (f.datatype != pcl::PCLPointField::FLOAT32 || f.count != 1)
      throw InputError(file.string(), 0, f.name, "expected FLOAT32 fields of count 1");
    if (f.name == "x") ix = static_cast<int>(i);
    else if (f.name == "y") iy = static_cast<int>(i);
    else if (f.name == "z") iz = static_cast<int>(i);
    else {
      c.field_names.push_back(f.name);
      fidx.push_back(static_cast<int>(i));
    }
  }
  if (ix < 0 || iy < 0 || iz < 0) throw InputError(file.string(), 0, "", "expected fields x, y, z");
  const std::size_t n = static_cast<std::size_t>(pc.width) * pc.height;
  auto get = [&](std::size_t p, int fi) {
    float v;
    std::memcpy(&v, pc.data.data() + p * pc.point_step + pc.fields[fi].offset, 4);
    return v;
  };
  for (std::size_t p = 0; p < n; ++p) {
    c.xyz.push_back(get(p, ix));
    c.xyz.push_back(get(p, iy));
    c.xyz.push_back(get(p, iz));
    for (int fi : fidx) c.fields.push_back(get(p, fi));
  }
  return c;
}

}  // namespace vsing

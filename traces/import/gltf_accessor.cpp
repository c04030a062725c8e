#include "traces/import/gltf_accessor.hpp"

#include <algorithm>
#include <cstring>

#include "traces/import/import_error.hpp"

namespace blursim::traces::gltf {
namespace {

// No real asset comes near this; it stops a forged `count` from allocating without bound when
// the accessor has no buffer view to bound it.
constexpr std::uint64_t max_unbacked_elements = std::uint64_t{1} << 26;

std::uint64_t component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

// Matrices of 1- and 2-byte components pad each column to 4 bytes (glTF 2.0 §3.6.2.4).
struct Layout {
  std::uint64_t rows = 1;
  std::uint64_t columns = 1;
  std::uint64_t column_stride = 0;
  std::uint64_t element_size = 0;
};

Layout layout_of(int type, int component_type) {
  const std::uint64_t size = component_size(component_type);
  Layout layout;
  switch (type) {
    case TINYGLTF_TYPE_MAT2:
      layout.rows = layout.columns = 2;
      break;
    case TINYGLTF_TYPE_MAT3:
      layout.rows = layout.columns = 3;
      break;
    case TINYGLTF_TYPE_MAT4:
      layout.rows = layout.columns = 4;
      break;
    default:
      layout.rows = static_cast<std::uint64_t>(type_components(type));
      break;
  }
  layout.column_stride = layout.rows * size;
  if (layout.columns > 1) layout.column_stride = (layout.column_stride + 3) / 4 * 4;
  layout.element_size = layout.column_stride * layout.columns;
  return layout;
}

double read_component(const unsigned char* p, int component_type, bool normalized) {
  // memcpy: buffer data need not be aligned for the component type
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      std::int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      std::uint8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? v / 255.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return normalized ? v / 4294967295.0 : v;
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

// A checked window into a buffer view: `count` elements of `element_size` bytes, `stride` apart,
// starting `offset` bytes into the view.
struct Window {
  const unsigned char* base = nullptr;
  std::uint64_t stride = 0;
};

Window window(const tinygltf::Model& model, int buffer_view, std::uint64_t offset,
              std::uint64_t count, std::uint64_t element_size, bool strided,
              const std::string& what) {
  if (buffer_view < 0 || static_cast<std::size_t>(buffer_view) >= model.bufferViews.size()) {
    throw ImportError(what + ": buffer view " + std::to_string(buffer_view) + " does not exist");
  }
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(buffer_view)];
  const std::string view_name = what + ": buffer view " + std::to_string(buffer_view);
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
    throw ImportError(view_name + " refers to buffer " + std::to_string(view.buffer) +
                      ", which does not exist");
  }
  const tinygltf::Buffer& buffer = model.buffers[static_cast<std::size_t>(view.buffer)];
  const std::uint64_t view_offset = view.byteOffset;
  const std::uint64_t view_length = view.byteLength;
  if (view_offset > buffer.data.size() || view_length > buffer.data.size() - view_offset) {
    throw ImportError(view_name + " (bytes " + std::to_string(view_offset) + " + " +
                      std::to_string(view_length) + ") runs past the end of buffer " +
                      std::to_string(view.buffer) + " (" + std::to_string(buffer.data.size()) +
                      " bytes)");
  }
  std::uint64_t stride = element_size;
  if (strided && view.byteStride != 0) {
    stride = view.byteStride;
    if (stride < element_size) {
      throw ImportError(view_name + ": byteStride " + std::to_string(stride) +
                        " is smaller than the element size " + std::to_string(element_size));
    }
  }
  if (count > 0) {
    // the last element ends at offset + stride·(count−1) + element_size; divide to avoid overflow
    if (offset > view_length || element_size > view_length - offset ||
        (count - 1) > (view_length - offset - element_size) / stride) {
      throw ImportError(what + ": " + std::to_string(count) + " elements of " +
                        std::to_string(element_size) + " bytes (stride " + std::to_string(stride) +
                        ") from offset " + std::to_string(offset) + " run past the end of " +
                        "buffer view " + std::to_string(buffer_view) + " (" +
                        std::to_string(view_length) + " bytes)");
    }
  }
  return {buffer.data.data() + view_offset + offset, stride};
}

// Reads the accessor into doubles (exact for every component type, also 32-bit indices).
std::vector<double> read_doubles(const tinygltf::Model& model, int accessor_index,
                                 std::initializer_list<int> allowed_types, const std::string& where,
                                 int& components_out, std::size_t& count_out) {
  const std::string what = where + ": accessor " + std::to_string(accessor_index);
  if (accessor_index < 0 || static_cast<std::size_t>(accessor_index) >= model.accessors.size()) {
    throw ImportError(what + " does not exist (the file has " +
                      std::to_string(model.accessors.size()) + " accessors)");
  }
  const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(accessor_index)];
  if (std::find(allowed_types.begin(), allowed_types.end(), accessor.type) == allowed_types.end()) {
    throw ImportError(what + " has type " + std::to_string(accessor.type) +
                      ", which is not allowed for this use");
  }
  if (component_size(accessor.componentType) == 0) {
    throw ImportError(what + " has an invalid componentType " +
                      std::to_string(accessor.componentType));
  }
  const Layout layout = layout_of(accessor.type, accessor.componentType);
  const int components = static_cast<int>(layout.rows * layout.columns);
  const std::uint64_t count = accessor.count;
  const std::uint64_t csize = component_size(accessor.componentType);

  std::vector<double> values;
  if (accessor.bufferView < 0) {
    // no buffer view: all zeros (§3.6.2.3), typically the base of a sparse accessor
    if (count > max_unbacked_elements) {
      throw ImportError(what + " has no buffer view and an implausible count " +
                        std::to_string(count));
    }
    values.assign(count * static_cast<std::uint64_t>(components), 0.0);
  } else {
    const Window w = window(model, accessor.bufferView, accessor.byteOffset, count,
                            layout.element_size, true, what);
    values.resize(count * static_cast<std::uint64_t>(components));
    std::size_t out = 0;
    for (std::uint64_t e = 0; e < count; ++e) {
      const unsigned char* element = w.base + e * w.stride;
      for (std::uint64_t c = 0; c < layout.columns; ++c) {
        for (std::uint64_t r = 0; r < layout.rows; ++r) {
          values[out++] = read_component(element + c * layout.column_stride + r * csize,
                                         accessor.componentType, accessor.normalized);
        }
      }
    }
  }

  if (accessor.sparse.isSparse) {
    const auto& sparse = accessor.sparse;
    const std::string sparse_what = what + " (sparse)";
    if (sparse.count < 0 || static_cast<std::uint64_t>(sparse.count) > count) {
      throw ImportError(sparse_what + ": count " + std::to_string(sparse.count) +
                        " exceeds the accessor count " + std::to_string(count));
    }
    const int index_type = sparse.indices.componentType;
    if (index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
      throw ImportError(sparse_what + ": invalid index componentType " +
                        std::to_string(index_type));
    }
    const auto n = static_cast<std::uint64_t>(sparse.count);
    const std::uint64_t isize = component_size(index_type);
    const Window iw = window(model, sparse.indices.bufferView,
                             static_cast<std::uint64_t>(std::max(0, sparse.indices.byteOffset)), n,
                             isize, false, sparse_what + " indices");
    const Window vw = window(model, sparse.values.bufferView,
                             static_cast<std::uint64_t>(std::max(0, sparse.values.byteOffset)), n,
                             layout.element_size, false, sparse_what + " values");
    for (std::uint64_t k = 0; k < n; ++k) {
      const auto target =
          static_cast<std::uint64_t>(read_component(iw.base + k * isize, index_type, false));
      if (target >= count) {
        throw ImportError(sparse_what + ": index " + std::to_string(target) +
                          " is outside the accessor's " + std::to_string(count) + " elements");
      }
      const unsigned char* element = vw.base + k * layout.element_size;
      std::size_t out = target * static_cast<std::uint64_t>(components);
      for (std::uint64_t c = 0; c < layout.columns; ++c) {
        for (std::uint64_t r = 0; r < layout.rows; ++r) {
          values[out++] = read_component(element + c * layout.column_stride + r * csize,
                                         accessor.componentType, accessor.normalized);
        }
      }
    }
  }
  components_out = components;
  count_out = count;
  return values;
}

}  // namespace

int type_components(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
    case TINYGLTF_TYPE_MAT2:
      return 4;
    case TINYGLTF_TYPE_MAT3:
      return 9;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

FloatAccessor read_floats(const tinygltf::Model& model, int accessor,
                          std::initializer_list<int> allowed_types, const std::string& where) {
  FloatAccessor result;
  const std::vector<double> values =
      read_doubles(model, accessor, allowed_types, where, result.components, result.count);
  result.values.reserve(values.size());
  for (double v : values) result.values.push_back(static_cast<float>(v));
  return result;
}

std::vector<std::uint32_t> read_unsigned(const tinygltf::Model& model, int accessor,
                                         std::initializer_list<int> allowed_types,
                                         const std::string& where) {
  const auto& a = model.accessors;
  if (accessor >= 0 && static_cast<std::size_t>(accessor) < a.size()) {
    const int type = a[static_cast<std::size_t>(accessor)].componentType;
    if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
      throw ImportError(where + ": accessor " + std::to_string(accessor) +
                        " must have unsigned integer components, has componentType " +
                        std::to_string(type));
    }
    if (a[static_cast<std::size_t>(accessor)].normalized) {
      throw ImportError(where + ": accessor " + std::to_string(accessor) +
                        " must not be normalized");
    }
  }
  int components = 0;
  std::size_t count = 0;
  const std::vector<double> values =
      read_doubles(model, accessor, allowed_types, where, components, count);
  std::vector<std::uint32_t> result;
  result.reserve(values.size());
  for (double v : values) result.push_back(static_cast<std::uint32_t>(v));
  return result;
}

}  // namespace blursim::traces::gltf

// Light-field textures: the data a program samples, uploaded in the form its sampling code
// expects (docs/glsl-interface.md): a 2D array of views, or the volume layout, with the 8-bit
// data converted to linear bytes when the texture format asks for it.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <thread>

#include "lightshop/lightfield/color.h"
#include "lightshop/runtime/error.h"
#include "renderer_texture.h"

namespace lightshop::runtime {

namespace {

// out[i] = table[in[i]] for the colour bytes of RGBA texels, alpha copied: a whole texel per
// step, on both cores.
void convert_rgb_bytes(const std::uint8_t* in, std::uint8_t* out, size_t bytes,
                       const std::array<std::uint8_t, 256>& table) {
  auto run = [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; i += 4) {
      out[i] = table[in[i]];
      out[i + 1] = table[in[i + 1]];
      out[i + 2] = table[in[i + 2]];
      out[i + 3] = in[i + 3];
    }
  };
  const size_t texels = bytes / 4;
  constexpr size_t kMinTexelsPerThread = size_t{1} << 18;
  const size_t threads = std::clamp<size_t>(
      std::min<size_t>(std::thread::hardware_concurrency(), texels / kMinTexelsPerThread), 1, 8);
  std::vector<std::thread> pool;
  const size_t share = (texels + threads - 1) / threads * 4;
  for (size_t t = 1; t < threads; ++t)
    pool.emplace_back(run, std::min(bytes, t * share), std::min(bytes, (t + 1) * share));
  run(0, std::min(bytes, share));
  for (std::thread& t : pool) t.join();
}

// The byte map from premultiplied sRGB to premultiplied linear (or square-root) bytes, for the
// texel formats that upload converted 8-bit data; none for those that upload the bytes as stored.
std::optional<std::array<std::uint8_t, 256>> linear_table(TexelFormat format) {
  if (format == TexelFormat::Srgb || format == TexelFormat::Encoded || format == TexelFormat::Raw)
    return std::nullopt;
  std::array<std::uint8_t, 256> to_linear{};
  for (int v = 0; v < 256; ++v) {
    float linear = lightfield::srgb8_to_linear(static_cast<std::uint8_t>(v));
    if (format == TexelFormat::Square) linear = std::sqrt(linear);
    to_linear[v] = static_cast<std::uint8_t>(std::lround(linear * 255.0f));
  }
  return to_linear;
}

}  // namespace

void Renderer::upload(int id, const lightfield::LightField& lf, bool with_depth) {
  context_.make_current();
  GLint max_size = 0, max_layers = 0;
  gl_.GetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  gl_.GetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &max_layers);
  if (lf.width() > max_size || lf.height() > max_size)
    throw Error(codes::gl_limit, "its views are " + std::to_string(lf.width()) + "x" +
                                     std::to_string(lf.height()) + "; this GL allows " +
                                     std::to_string(max_size) + " (GL_MAX_TEXTURE_SIZE)");
  if (lf.layer_count() > max_layers)
    throw Error(codes::gl_limit, "it has " + std::to_string(lf.layer_count()) + " layers; this GL allows " +
                                     std::to_string(max_layers) + " (GL_MAX_ARRAY_TEXTURE_LAYERS)");

  const scene::LightFieldRef* ref = has_scene_ && id >= 0 && id < static_cast<int>(scene_.lightfields.size())
                                        ? &scene_.lightfields[id]
                                        : nullptr;
  auto texture = std::make_unique<Texture>();
  texture->geometry = lf.geometry();
  bool ray_table = lf.content() == lightfield::Content::ray_table;
  texture->kind = ray_table ? modes::Kind::ray_table
                  : lf.geometry().parameterization == lightfield::Parameterization::sphere_plane
                      ? modes::Kind::sphere_plane
                      : modes::Kind::two_plane;

  const bool volume = !ray_table && use_volume(lf);
  texture->target = volume ? GL_TEXTURE_3D : GL_TEXTURE_2D_ARRAY;
  gl_.GenTextures(1, &texture->id);
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(texture->target, texture->id);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const GLsizei w = lf.width(), h = lf.height(), layers = lf.layer_count();
  const GLsizei payload_size = static_cast<GLsizei>(lf.payload().size());
  if (ray_table) {
    // Position and direction multiplied by the existence flag, so that filtering averages only the
    // rays that exist (warp_lookup.glsl divides by the filtered flag).
    std::span<const float> raw = lf.rgba32f();
    std::vector<float> data(raw.begin(), raw.end());
    const size_t texels = static_cast<size_t>(w) * h;
    for (int view = 0; view < lf.geometry().view_count(); ++view) {
      float* pos = &data[(static_cast<size_t>(view) * 2) * texels * 4];
      float* dir = &data[(static_cast<size_t>(view) * 2 + 1) * texels * 4];
      for (size_t t = 0; t < texels; ++t) {
        float e = dir[t * 4 + 3] > 0.5f ? 1.0f : 0.0f;
        for (int k = 0; k < 3; ++k) {
          pos[t * 4 + k] *= e;
          dir[t * 4 + k] *= e;
        }
        pos[t * 4 + 3] = e;
        dir[t * 4 + 3] = e;
      }
    }
    gl_.TexStorage3D(GL_TEXTURE_2D_ARRAY, 1, GL_RGBA32F, w, h, layers);
    gl_.TexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, 0, w, h, layers, GL_RGBA, GL_FLOAT, data.data());
  } else if (volume) {
    upload_volume(lf, *texture, ref ? ref->wrap : scene::Wrap::border);
  } else {
    switch (lf.encoding()) {
      case lightfield::Encoding::rgba8: {
        gl_.TexStorage3D(GL_TEXTURE_2D_ARRAY, 1, rgba8_internal_format(*texture), w, h, layers);
        const std::optional<std::array<std::uint8_t, 256>> table = linear_table(texel_format_);
        const auto* in = reinterpret_cast<const std::uint8_t*>(lf.payload().data());
        if (!table) {
          const auto start = std::chrono::steady_clock::now();
          gl_.TexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, 0, w, h, layers, GL_RGBA, GL_UNSIGNED_BYTE, in);
          times_.texture_upload += ms_since(start);
          break;
        }
        // Converted a few views at a time into one small buffer that stays in the cache, and
        // uploaded from there: no second copy of the whole light field.
        const size_t layer_bytes = lf.layer_bytes();
        constexpr size_t kChunkBytes = size_t{4} << 20;
        const int per_chunk = static_cast<int>(std::clamp<size_t>(
            kChunkBytes / std::max<size_t>(layer_bytes, 1), 1, static_cast<size_t>(layers)));
        std::vector<std::uint8_t> chunk(static_cast<size_t>(per_chunk) * layer_bytes);
        for (int z = 0; z < layers; z += per_chunk) {
          const int n = std::min(per_chunk, layers - z);
          auto start = std::chrono::steady_clock::now();
          convert_rgb_bytes(in + static_cast<size_t>(z) * layer_bytes, chunk.data(),
                            static_cast<size_t>(n) * layer_bytes, *table);
          times_.texel_convert += ms_since(start);
          start = std::chrono::steady_clock::now();
          gl_.TexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, z, w, h, n, GL_RGBA, GL_UNSIGNED_BYTE,
                            chunk.data());
          times_.texture_upload += ms_since(start);
        }
        break;
      }
      case lightfield::Encoding::bc1:
      case lightfield::Encoding::bc3: {
        // Uploaded as they are: the texture unit decodes S3TC (and sRGB) itself.
        GLenum format = lf.encoding() == lightfield::Encoding::bc1 ? GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT
                                                                   : GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT;
        gl_.TexStorage3D(GL_TEXTURE_2D_ARRAY, 1, format, w, h, layers);
        gl_.CompressedTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, 0, w, h, layers, format, payload_size,
                                    lf.payload().data());
        break;
      }
      case lightfield::Encoding::rgba16f:
        gl_.TexStorage3D(GL_TEXTURE_2D_ARRAY, 1, GL_RGBA16F, w, h, layers);
        gl_.TexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, 0, w, h, layers, GL_RGBA, GL_HALF_FLOAT,
                          lf.payload().data());
        break;
      case lightfield::Encoding::rgba32f:
        gl_.TexStorage3D(GL_TEXTURE_2D_ARRAY, 1, GL_RGBA32F, w, h, layers);
        gl_.TexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, 0, w, h, layers, GL_RGBA, GL_FLOAT,
                          lf.payload().data());
        break;
    }
  }
  scene::Sampling sampling = ref ? ref->sampling : scene::Sampling::quadralinear;
  scene::Wrap wrap = ref ? ref->wrap : scene::Wrap::border;
  GLint filter = sampling == scene::Sampling::nearest ? GL_NEAREST : GL_LINEAR;
  GLint mode = wrap == scene::Wrap::clamp    ? GL_CLAMP_TO_EDGE
               : wrap == scene::Wrap::repeat ? GL_REPEAT
                                             : GL_CLAMP_TO_BORDER;
  const GLenum target = texture->target;
  gl_.TexParameteri(target, GL_TEXTURE_MIN_FILTER, filter);
  gl_.TexParameteri(target, GL_TEXTURE_MAG_FILTER, filter);
  gl_.TexParameteri(target, GL_TEXTURE_WRAP_S, mode);
  gl_.TexParameteri(target, GL_TEXTURE_WRAP_T, mode);
  // The volume's depth never leaves its slices; the pads do the views' wrap.
  if (target == GL_TEXTURE_3D) gl_.TexParameteri(target, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  const float border[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  gl_.TexParameterfv(target, GL_TEXTURE_BORDER_COLOR, border);
  check_gl("uploading a light field texture");
  if (with_depth) {
    upload_depth(lf, *texture);
    for (GLenum name : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER})
      gl_.TexParameteri(GL_TEXTURE_2D_ARRAY, name, filter);
    gl_.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, mode);
    gl_.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, mode);
    gl_.TexParameterfv(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BORDER_COLOR, border);
    check_gl("uploading a light field's depth");
  }
  textures_[id] = std::move(texture);
}

void Renderer::upload_depth(const lightfield::LightField& lf, Texture& texture) {
  // (depth · e, e) per texel, e = 1 for a finite depth (sample_depth.glsl): one view at a time
  // through a buffer of one view, so that the whole light field is never copied.
  const GLsizei w = lf.width(), h = lf.height(), views = lf.geometry().view_count();
  gl_.GenTextures(1, &texture.depth_id);
  gl_.BindTexture(GL_TEXTURE_2D_ARRAY, texture.depth_id);
  gl_.TexStorage3D(GL_TEXTURE_2D_ARRAY, 1, GL_RG32F, w, h, views);
  std::vector<float> view(static_cast<size_t>(w) * static_cast<size_t>(h) * 2);
  for (int v = 0; v < views; ++v) {
    std::span<const float> map = lf.view_depth(v);
    for (size_t i = 0; i < map.size(); ++i) {
      const bool known = std::isfinite(map[i]);
      view[i * 2] = known ? map[i] : 0.0f;
      view[i * 2 + 1] = known ? 1.0f : 0.0f;
    }
    gl_.TexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, v, w, h, 1, GL_RG, GL_FLOAT, view.data());
  }
}

std::optional<TextureLayout> Renderer::texture_layout(int id) const {
  auto it = textures_.find(id);
  if (it == textures_.end()) return std::nullopt;
  return it->second->target == GL_TEXTURE_3D ? TextureLayout::Volume : TextureLayout::Array;
}

bool Renderer::use_volume(const lightfield::LightField& lf) const {
  if (layout_ == TextureLayout::Array) return false;
  if (lf.content() != lightfield::Content::color ||
      lf.geometry().parameterization != lightfield::Parameterization::two_plane)
    return false;
  // S3TC has no 3D form: compressed light fields stay 2D arrays.
  if (lf.encoding() == lightfield::Encoding::bc1 || lf.encoding() == lightfield::Encoding::bc3) return false;
  // Plain GL_RGBA8 is filtered on llvmpipe's fast 8-bit path in a 2D array, but a 3D texture's
  // trilinear fetches are not (docs/performance.md): 8-bit data stays a 2D array unless asked.
  if (layout_ == TextureLayout::Auto && lf.encoding() == lightfield::Encoding::rgba8 &&
      texel_format_ != TexelFormat::Srgb)
    return false;
  GLint max3d = 0;
  gl_.GetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3d);
  const long long depth = static_cast<long long>(lf.rows()) * (lf.cols() + 2);
  return lf.width() <= max3d && lf.height() <= max3d && depth <= max3d;
}

void Renderer::upload_volume(const lightfield::LightField& lf, Texture& texture, scene::Wrap wrap) {
  // Each row of views: [pad, column 0 … column Nu-1, pad]; the pads hold what a column index just
  // outside the row must see: transparent black (border), the edge view (clamp) or the view at
  // the row's other end (repeat).
  const GLsizei w = lf.width(), h = lf.height(), cols = lf.cols(), rows = lf.rows();
  GLenum internal = 0, type = GL_UNSIGNED_BYTE;
  std::vector<std::byte> scratch;
  std::span<const std::byte> texels = lf.payload();
  if (lf.encoding() == lightfield::Encoding::rgba8) {
    internal = rgba8_internal_format(texture);
    texels = rgba8_texels(lf, scratch);
  }
  if (lf.encoding() == lightfield::Encoding::rgba16f) internal = GL_RGBA16F, type = GL_HALF_FLOAT;
  if (lf.encoding() == lightfield::Encoding::rgba32f) internal = GL_RGBA32F, type = GL_FLOAT;
  const size_t layer_bytes = lf.layer_bytes();
  auto layer = [&](int c, int r) {
    return texels.data() + static_cast<size_t>(lf.layer_index(c, r)) * layer_bytes;
  };
  gl_.BindTexture(GL_TEXTURE_3D, texture.id);
  gl_.TexStorage3D(GL_TEXTURE_3D, 1, internal, w, h, rows * (cols + 2));
  const std::vector<std::byte> zeros(layer_bytes);
  auto slice = [&](int z, const void* data) {
    gl_.TexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, z, w, h, 1, GL_RGBA, type, data);
  };
  for (int r = 0; r < rows; ++r) {
    const int base = r * (cols + 2);
    for (int c = 0; c < cols; ++c) slice(base + 1 + c, layer(c, r));
    const void* left = zeros.data();
    const void* right = zeros.data();
    if (wrap == scene::Wrap::clamp) {
      left = layer(0, r);
      right = layer(cols - 1, r);
    } else if (wrap == scene::Wrap::repeat) {
      left = layer(cols - 1, r);
      right = layer(0, r);
    }
    slice(base, left);
    slice(base + cols + 1, right);
  }
}

unsigned Renderer::rgba8_internal_format(Texture& texture) const {
  switch (texel_format_) {
    case TexelFormat::Srgb:
      return GL_SRGB8_ALPHA8;
    case TexelFormat::Auto:
    case TexelFormat::Linear:
    case TexelFormat::Raw:
      return GL_RGBA8;
    case TexelFormat::Square:
      texture.decode = modes::Decode::square_root;
      return GL_RGBA8;
    case TexelFormat::Encoded:
      texture.decode = modes::Decode::srgb;
      return GL_RGBA8;
  }
  return GL_RGBA8;
}

std::span<const std::byte> Renderer::rgba8_texels(const lightfield::LightField& lf,
                                                  std::vector<std::byte>& scratch) const {
  const std::optional<std::array<std::uint8_t, 256>> table = linear_table(texel_format_);
  if (!table) return lf.payload();
  std::span<const std::byte> in = lf.payload();
  scratch.resize(in.size());
  convert_rgb_bytes(reinterpret_cast<const std::uint8_t*>(in.data()),
                    reinterpret_cast<std::uint8_t*>(scratch.data()), in.size(), *table);
  return scratch;
}

}  // namespace lightshop::runtime

// Reading micro-CT volumes and writing label volumes: multi-page TIFF stacks
// (one page per z slice), MetaImage (.mhd header + .raw data, or .mha with the
// data inline) and HDF5 datasets (`file.h5:/path/to/dataset`, shape (nz, ny, nx)).
// Every reader returns a GrayVolume in regolith's axis convention (x fastest,
// then y, then z) with the voxel size in metres taken from the file (0 when the
// file does not say), and throws InputError, with a message that begins with
// the file name, for a missing, corrupt, truncated or inconsistent file; none
// prints to stderr. 8-bit and unsigned 16-bit data keep their values; other
// element types are mapped onto 0..65535 with the mapping recorded in
// GrayVolume::value_offset and value_scale (original = offset + scale * level).
// Every writer writes to a temporary file beside its target and renames it into
// place only when complete, so a failed write leaves no output behind.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "preprocessing/volume.hpp"

namespace regolith::prep {

/// Reads a volume, choosing the format by extension (case-insensitive):
/// `.tif`/`.tiff` a TIFF stack, `.mhd`/`.mha` MetaImage, `FILE.h5:/dataset` or
/// `FILE.hdf5:/dataset` an HDF5 dataset. Anything else: InputError.
GrayVolume read_volume(const std::string& spec);

/// MetaImage: NDims 2 (read as nz = 1) or 3, one channel, element types MET_UCHAR,
/// MET_CHAR, MET_USHORT, MET_SHORT, MET_UINT, MET_INT, MET_ULONG, MET_LONG,
/// MET_ULONG_LONG, MET_LONG_LONG, MET_FLOAT, MET_DOUBLE, either byte order,
/// HeaderSize (-1: the data are the last bytes of the file), ElementDataFile
/// a raw file beside the header, LOCAL (inline, .mha) or LIST (one file per
/// slice), zlib-compressed data (CompressedData = True) where zlib is available.
/// The data must be exactly as large as the header says.
/// ElementSpacing (else ElementSize) is read as millimetres (ITK convention)
/// and must be isotropic.
GrayVolume read_metaimage(const std::filesystem::path& path);

/// Multi-page TIFF, one page per z slice, all pages of the same size and type:
/// 8/16/32-bit unsigned or signed integer or 32/64-bit float, one sample per
/// pixel, strips or tiles, any compression libtiff was built with. Voxel size
/// from an ImageJ ImageDescription (unit= micron/um/mm/nm/cm/m, pixel width
/// 1/XResolution, spacing= for z) or from XResolution with ResolutionUnit inch
/// or cm (the screen defaults 72 and 96 dpi are taken as "unknown"); else 0.
GrayVolume read_tiff_stack(const std::filesystem::path& path);

/// A 3D integer or float dataset of shape (nz, ny, nx). Voxel size from the
/// attribute `voxel_size` (metres) of the dataset or else of the file's root
/// group, or else from `element_size_um` (micrometres, 3 equal values, the
/// ImageJ/ilastik convention); 0 when none is present.
GrayVolume read_hdf5_volume(const std::filesystem::path& path, const std::string& dataset);

/// Label volume as MetaImage, MET_USHORT (bits 16; every label must be <= 65535)
/// or MET_UINT (bits 32). `.mhd` writes the header and `<stem>.raw` beside it
/// (the raw first, each atomically), `.mha` one file with the data inline.
/// Little endian; ElementSpacing in millimetres (omitted when voxel_size is 0).
void write_metaimage(const std::filesystem::path& path, const LabelVolume& labels, int bits);

/// Gray volume as MetaImage: MET_UCHAR when bits is 8 (and every value fits),
/// else MET_USHORT. value_offset and value_scale are not stored.
void write_metaimage(const std::filesystem::path& path, const GrayVolume& gray);

/// Label volume as a multi-page TIFF, 16- or 32-bit unsigned, one page per z,
/// with an ImageJ description (spacing and XResolution in microns). BigTIFF
/// when the data would not fit a classic TIFF.
void write_tiff_stack(const std::filesystem::path& path, const LabelVolume& labels, int bits);

/// Gray volume as a multi-page TIFF, 8-bit when bits is 8 (and every value fits), else 16-bit.
void write_tiff_stack(const std::filesystem::path& path, const GrayVolume& gray);

/// Writes a label volume by extension (.mhd, .mha, .tif, .tiff), 16 bits when the
/// largest label is <= 65535, else 32.
void write_labels(const std::filesystem::path& path, const LabelVolume& labels);

/// Sample types of volume files, for gray_from_samples.
enum class SampleType { u8, i8, u16, i16, u32, i32, u64, i64, f32, f64 };

/// Bytes per sample of `type`.
std::size_t sample_bytes(SampleType type);

/// Converts dims.count() samples of `type` in native byte order (`samples`
/// need not be aligned) to gray levels: u8 keeps its values (bits 8), u16 too
/// (bits 16); i8 and i16 keep theirs when none is negative, else are shifted by
/// 128 / 32768 (value_offset -128 / -32768); wider integers whose range spans at
/// most 65536 values are shifted by their minimum (exact); everything else is
/// mapped linearly, min -> 0 and max -> 65535. NaN or infinite values:
/// InputError naming `source`.
GrayVolume gray_from_samples(Dims dims, double voxel_size, SampleType type, const void* samples,
                             const std::string& source);

}  // namespace regolith::prep

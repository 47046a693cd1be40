// The HDF5 file driver formsim writes its files with: POSIX pread/pwrite like HDF5's default
// (sec2), with the same features so that the bytes are the same, and a new file's small
// pieces built in memory and written in one piece at its end; except that a failed write
// (a full disk, EIO) is not reported to libhdf5. libhdf5 1.10 does not survive its own error
// paths after a failed write: H5Ocopy frees a datatype twice, a failed close frees the file but
// keeps its identifier. So the driver records the first error, keeps what it could not write in
// memory (later reads see it: libhdf5's view of the file stays consistent) and the writer asks
// after each dataset, each copy and at the end (writeError) and throws. The file is then removed
// by writeAtomically, unread.
//
// Private to src/io/ (it names HDF5 types); only h5.cpp includes it.
#pragma once

#include <hdf5.h>

#include <string>

namespace formsim::h5 {

/// The driver's identifier, registered once.
hid_t guardedDriver();

/// The errno of the first write, truncate or close of `file` that failed (0 when none did);
/// `file` is any object of a file opened with the driver (others answer 0).
int writeError(hid_t file);

/// Writes what a new file opened with the driver holds in memory (its small pieces, built
/// there first) to the file now; `file_object` is any object of the file (others: nothing).
/// Its failure is the file's write error (writeError). A close writes it too.
void writeImage(hid_t file_object);

/// The errno of a failed close of a file opened with the driver (or of its truncate then), 0
/// when it succeeded; reset by the call. Asked right after the close.
int takeClosingError();

}  // namespace formsim::h5

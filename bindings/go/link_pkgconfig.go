//go:build !trifocal_nopkgconfig

package trifocal

// Compiler and linker flags come from pkg-config (trifocal.pc): set
// PKG_CONFIG_PATH to the absolute path of PREFIX/lib/pkgconfig after
// `cmake --install ... --prefix PREFIX`; nothing else is needed. The Libs
// line of trifocal.pc carries -Wl,-rpath,${libdir}, which cgo's allow-list
// for linker flags accepts, so programs find libtrifocal.so.1 at run time
// without LD_LIBRARY_PATH. CGO_CFLAGS and CGO_LDFLAGS, if set, are added.
// Build with -tags trifocal_nopkgconfig to skip pkg-config and give every
// flag through CGO_CFLAGS/CGO_LDFLAGS.

// #cgo pkg-config: trifocal
import "C"

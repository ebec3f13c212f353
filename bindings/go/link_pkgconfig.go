//go:build !trifocal_nopkgconfig

package trifocal

// Compiler and linker flags come from pkg-config (trifocal.pc): set
// PKG_CONFIG_PATH=PREFIX/lib/pkgconfig after `cmake --install ... --prefix
// PREFIX`. CGO_CFLAGS and CGO_LDFLAGS are added to them (for example
// CGO_LDFLAGS=-Wl,-rpath,PREFIX/lib). Build with -tags trifocal_nopkgconfig
// to skip pkg-config and give every flag through CGO_CFLAGS/CGO_LDFLAGS.

// #cgo pkg-config: trifocal
import "C"

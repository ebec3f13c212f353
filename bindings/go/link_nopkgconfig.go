//go:build trifocal_nopkgconfig

package trifocal

// Without pkg-config: only -ltrifocal is given here; put the include and
// library directories into CGO_CFLAGS (-IPREFIX/include) and CGO_LDFLAGS
// (-LPREFIX/lib, and -Wl,-rpath,PREFIX/lib or LD_LIBRARY_PATH at run time).

// #cgo LDFLAGS: -ltrifocal
import "C"

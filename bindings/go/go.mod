// The Go binding lives in the libtrifocal repository, in bindings/go, so its
// module path is the repository's path plus that folder (its versions are
// tagged bindings/go/vX.Y.Z).
module github.com/libtrifocal/libtrifocal/bindings/go

go 1.21

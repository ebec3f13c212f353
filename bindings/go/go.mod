module github.com/libtrifocal/trifocal-go

go 1.21

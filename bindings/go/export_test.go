package trifocal

// Test hooks (cgo is not allowed in _test files, so these live in the
// package and are exported to the tests here).

// LiveHandles is the number of C handles created and not yet destroyed.
func LiveHandles() int64 { return liveHandles.Load() }

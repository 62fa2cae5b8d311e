# proto: nothing to build yet.

# server: nothing to build yet.

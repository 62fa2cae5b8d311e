# client: nothing to build yet.

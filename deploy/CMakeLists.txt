# deploy: nothing to build yet.

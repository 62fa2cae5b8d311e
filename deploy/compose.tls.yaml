# TLS and a bearer token for the compose deployment, as an override file:
#
#   deploy/tls/make-test-certs.sh /tmp/gitstar-tls        # or your own server.crt, server.key, ca.crt, token
#   GITSTAR_TLS_DIR=/tmp/gitstar-tls GITSTAR_LISTEN=0.0.0.0:50051 \
#     docker compose -f deploy/compose.yaml -f deploy/compose.tls.yaml up -d
#   gitstar --server 127.0.0.1:50051 --tls-ca /tmp/gitstar-tls/ca.crt --token-file /tmp/gitstar-tls/token info
#
# The server reads its TLS settings from the environment (flags would replace compose.yaml's whole command).
# The files are read at start: rotate them by replacing the files and `docker compose restart gitstar-server`.
# Keys must be readable by UID 10001. See docs/deploy.md §6.
services:
  gitstar-server:
    environment:
      GITSTAR_TLS_CERT: /etc/gitstar-tls/server.crt
      GITSTAR_TLS_KEY: /etc/gitstar-tls/server.key
      GITSTAR_TOKEN_FILE: /etc/gitstar-tls/token
      # For the CLI of the health check (health itself needs no token): trust the CA, and check the name the
      # certificate carries when it does not list 127.0.0.1.
      GITSTAR_TLS_CA: /etc/gitstar-tls/ca.crt
      GITSTAR_TLS_SERVER_NAME: ${GITSTAR_TLS_SERVER_NAME:-localhost}
    volumes:
      - ${GITSTAR_TLS_DIR:?set GITSTAR_TLS_DIR to the directory holding server.crt, server.key, ca.crt and token}:/etc/gitstar-tls:ro

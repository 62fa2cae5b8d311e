#!/usr/bin/env bash
# Makes throw-away certificates for the transport-security tests, at test time, with openssl:
#   ca.crt ca.key                 a test CA
#   server.crt server.key         signed by it, for 127.0.0.1, ::1 and localhost (serverAuth)
#   client.crt client.key         signed by it, CN gitstar-test-client (clientAuth), for mutual TLS
#   rogue-ca.crt rogue-client.*   a client certificate from another CA, which an mTLS server must refuse
#   token                         a random bearer token; wrong-token holds a different one
#
#   deploy/tls/make-test-certs.sh [--verify] OUT_DIR
#
# Keys are EC P-256 and certificates last 2 days: they exist only for one test run. --verify also checks the
# chains, names and key usages, and exits non-zero if anything is off. Never use these files in production.
set -euo pipefail

verify=0
if [ "${1:-}" = --verify ]; then verify=1; shift; fi
[ $# -eq 1 ] || { echo "usage: make-test-certs.sh [--verify] OUT_DIR" >&2; exit 2; }
out="$1"
mkdir -p "$out"
cd "$out"
umask 077

key() { openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1" 2>/dev/null; }

# CA $1 (file stem) with subject CN $2.
make_ca() {
  key "$1.key"
  openssl req -x509 -new -key "$1.key" -sha256 -days 2 -subj "/O=gitstar tests/CN=$2" \
    -addext "basicConstraints=critical,CA:TRUE,pathlen:0" -addext "keyUsage=critical,keyCertSign,cRLSign" \
    -out "$1.crt"
}

# Leaf $1 signed by CA $2, subject CN $3, extensions file content $4.
make_leaf() {
  key "$1.key"
  openssl req -new -key "$1.key" -subj "/O=gitstar tests/CN=$3" -out "$1.csr"
  printf '%s\n' "$4" >"$1.ext"
  openssl x509 -req -in "$1.csr" -CA "$2.crt" -CAkey "$2.key" -CAcreateserial -sha256 -days 2 \
    -extfile "$1.ext" -out "$1.crt" 2>/dev/null
  rm -f "$1.csr" "$1.ext"
}

make_ca ca "gitstar test CA"
make_leaf server ca localhost "basicConstraints=CA:FALSE
keyUsage=critical,digitalSignature
extendedKeyUsage=serverAuth
subjectAltName=IP:127.0.0.1,IP:::1,DNS:localhost"
make_leaf client ca gitstar-test-client "basicConstraints=CA:FALSE
keyUsage=critical,digitalSignature
extendedKeyUsage=clientAuth"
make_ca rogue-ca "untrusted CA"
make_leaf rogue-client rogue-ca gitstar-rogue-client "basicConstraints=CA:FALSE
keyUsage=critical,digitalSignature
extendedKeyUsage=clientAuth"
openssl rand -hex 32 >token
openssl rand -hex 32 >wrong-token
rm -f ./*.srl
# The server process may run as another user in a container test; certificates are public, keys stay 0600.
chmod 0644 ./*.crt

if [ "$verify" -eq 1 ]; then
  openssl verify -CAfile ca.crt -purpose sslserver server.crt
  openssl verify -CAfile ca.crt -purpose sslclient client.crt
  if openssl verify -CAfile ca.crt rogue-client.crt >/dev/null 2>&1; then
    echo "make-test-certs: the rogue client certificate must not verify against ca.crt" >&2
    exit 1
  fi
  openssl x509 -in server.crt -noout -ext subjectAltName | grep -q 'IP Address:127.0.0.1' ||
    { echo "make-test-certs: server.crt lacks IP 127.0.0.1" >&2; exit 1; }
  openssl x509 -in server.crt -noout -ext subjectAltName | grep -q 'DNS:localhost' ||
    { echo "make-test-certs: server.crt lacks DNS localhost" >&2; exit 1; }
  for pair in server client rogue-client; do
    [ "$(openssl pkey -in "$pair.key" -pubout)" = "$(openssl x509 -in "$pair.crt" -noout -pubkey)" ] ||
      { echo "make-test-certs: $pair.key does not match $pair.crt" >&2; exit 1; }
  done
  [ "$(cat token)" != "$(cat wrong-token)" ] && [ "$(wc -c <token)" -eq 65 ] ||
    { echo "make-test-certs: bad tokens" >&2; exit 1; }
  echo "make-test-certs: all certificates verify ($out)"
fi

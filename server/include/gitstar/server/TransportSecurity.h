#pragma once
// Transport security of the gRPC listener: TLS or mutual TLS from PEM files, an optional bearer token, and the
// rule that plaintext is only for loopback unless the operator says --insecure. See docs/deploy.md §6.

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <grpcpp/security/server_credentials.h>

namespace gitstar::server
{
    /** What the operator asked for on the command line; empty strings mean "not given". */
    struct TransportSecurityOptions
    {
        std::string tlsCert;
        std::string tlsKey;
        /** Client certificates are required and verified against this CA bundle when set (mutual TLS). */
        std::string tlsClientCa;
        std::string tokenFile;
        /** Allows plaintext on a non-loopback --listen address. */
        bool insecure{false};
    };

    /** A misconfiguration the operator must fix; the message names the flag. The server exits 2 on it. */
    class TransportSecurityError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /** True for 127.0.0.0/8, ::1 (also IPv4-mapped), localhost and unix: sockets: addresses other hosts cannot
        reach. An empty host, 0.0.0.0 and [::] bind every interface and are not loopback. */
    bool isLoopbackAddress(const std::string &address);

    /** The bearer token in path with trailing whitespace (the file's newline) removed; throws
        TransportSecurityError if the file cannot be read or holds no token. */
    std::string readBearerToken(const std::string &path);

    /** Credentials for the main gRPC listener, after checking every file and rule. */
    struct ServerTransport
    {
        std::shared_ptr<grpc::ServerCredentials> credentials;
        /** "tls", "mtls" or "plaintext", for the start-up log line. */
        std::string mode;
        bool tokenRequired{false};
        /** Things the operator should know (plaintext on a routable address), logged as warnings. */
        std::vector<std::string> warnings;
    };

    /** Builds the credentials for listenAddress; throws TransportSecurityError on a missing or unreadable file,
        a key that does not match its certificate, or plaintext on a routable address without insecure. */
    ServerTransport makeServerTransport(const TransportSecurityOptions &options, const std::string &listenAddress);
}  // namespace gitstar::server

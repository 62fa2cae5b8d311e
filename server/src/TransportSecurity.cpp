#include "gitstar/server/TransportSecurity.h"

#include <arpa/inet.h>

#include <fstream>
#include <sstream>

#include <grpcpp/security/server_credentials.h>
#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>

#include "gitstar/server/TokenAuth.h"

namespace gitstar::server
{
    namespace
    {
        struct BioFree
        {
            void operator()(BIO *bio) const { BIO_free(bio); }
        };
        struct X509Free
        {
            void operator()(X509 *certificate) const { X509_free(certificate); }
        };
        struct KeyFree
        {
            void operator()(EVP_PKEY *key) const { EVP_PKEY_free(key); }
        };
        using Bio = std::unique_ptr<BIO, BioFree>;
        using Certificate = std::unique_ptr<X509, X509Free>;
        using PrivateKey = std::unique_ptr<EVP_PKEY, KeyFree>;

        std::string readFile(const std::string &flag, const std::string &path)
        {
            std::ifstream in(path, std::ios::binary);
            if (!in)
            {
                throw TransportSecurityError(flag + ": cannot read '" + path + "'");
            }
            std::ostringstream text;
            text << in.rdbuf();
            if (in.bad())
            {
                throw TransportSecurityError(flag + ": cannot read '" + path + "'");
            }
            return text.str();
        }

        Bio memoryBio(const std::string &pem)
        {
            return Bio(BIO_new_mem_buf(pem.data(), static_cast<int>(pem.size())));
        }

        /** The first certificate of a PEM file; gRPC would only fail later, inside the handshake. */
        Certificate parseCertificate(const std::string &flag, const std::string &path, const std::string &pem)
        {
            auto bio = memoryBio(pem);
            Certificate certificate(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
            ERR_clear_error();
            if (!certificate)
            {
                throw TransportSecurityError(flag + ": '" + path + "' holds no PEM certificate");
            }
            return certificate;
        }

        PrivateKey parsePrivateKey(const std::string &path, const std::string &pem)
        {
            auto bio = memoryBio(pem);
            PrivateKey key(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
            ERR_clear_error();
            if (!key)
            {
                throw TransportSecurityError("--tls-key: '" + path + "' holds no unencrypted PEM private key");
            }
            return key;
        }

        std::string hostOf(const std::string &address)
        {
            std::string host = address;
            for (const char *scheme : {"ipv4:", "ipv6:", "dns:"})
            {
                if (host.rfind(scheme, 0) == 0)
                {
                    host = host.substr(std::char_traits<char>::length(scheme));
                }
            }
            if (!host.empty() && host.front() == '[')
            {
                const auto close = host.find(']');
                return close == std::string::npos ? host : host.substr(1, close - 1);
            }
            const auto colon = host.rfind(':');
            // More than one colon without brackets is a bare IPv6 address with no port.
            const bool hostAndPort = colon != std::string::npos && host.find(':') == colon;
            return hostAndPort ? host.substr(0, colon) : host;
        }

        /** Plaintext credentials that still run an auth metadata processor: gRPC's insecure credentials cannot
            carry one, its local credentials can, and they only accept peers on this host. */
        std::shared_ptr<grpc::ServerCredentials> localCredentials(const std::string &address)
        {
            const bool unixSocket = address.rfind("unix:", 0) == 0 || address.rfind("unix-abstract:", 0) == 0;
            return grpc::experimental::LocalServerCredentials(unixSocket ? UDS : LOCAL_TCP);
        }
    }  // namespace

    bool isLoopbackAddress(const std::string &address)
    {
        if (address.rfind("unix:", 0) == 0 || address.rfind("unix-abstract:", 0) == 0)
        {
            return true;
        }
        const std::string host = hostOf(address);
        if (host == "localhost")
        {
            return true;
        }
        in_addr v4{};
        if (inet_pton(AF_INET, host.c_str(), &v4) == 1)
        {
            return (ntohl(v4.s_addr) >> 24) == 127;
        }
        in6_addr v6{};
        if (inet_pton(AF_INET6, host.c_str(), &v6) == 1)
        {
            if (IN6_IS_ADDR_LOOPBACK(&v6))
            {
                return true;
            }
            return IN6_IS_ADDR_V4MAPPED(&v6) && v6.s6_addr[12] == 127;
        }
        return false;
    }

    std::string readBearerToken(const std::string &path)
    {
        std::string token = readFile("--token-file", path);
        const auto end = token.find_last_not_of(" \t\r\n\f\v");
        token.erase(end == std::string::npos ? 0 : end + 1);
        if (token.empty())
        {
            throw TransportSecurityError("--token-file: '" + path + "' is empty");
        }
        if (token.find_first_of("\r\n") != std::string::npos)
        {
            throw TransportSecurityError("--token-file: '" + path + "' must hold one line (the token)");
        }
        return token;
    }

    ServerTransport makeServerTransport(const TransportSecurityOptions &options, const std::string &listenAddress)
    {
        ServerTransport transport;
        const bool tls = !options.tlsCert.empty() || !options.tlsKey.empty();
        if (tls && (options.tlsCert.empty() || options.tlsKey.empty()))
        {
            throw TransportSecurityError(options.tlsCert.empty() ? "--tls-key needs --tls-cert"
                                                                 : "--tls-cert needs --tls-key");
        }
        if (!tls && !options.tlsClientCa.empty())
        {
            throw TransportSecurityError("--tls-client-ca needs --tls-cert and --tls-key");
        }
        std::string token;
        if (!options.tokenFile.empty())
        {
            token = readBearerToken(options.tokenFile);
            transport.tokenRequired = true;
        }

        if (tls)
        {
            grpc::SslServerCredentialsOptions ssl;
            grpc::SslServerCredentialsOptions::PemKeyCertPair pair;
            pair.cert_chain = readFile("--tls-cert", options.tlsCert);
            pair.private_key = readFile("--tls-key", options.tlsKey);
            const auto certificate = parseCertificate("--tls-cert", options.tlsCert, pair.cert_chain);
            const auto key = parsePrivateKey(options.tlsKey, pair.private_key);
            if (X509_check_private_key(certificate.get(), key.get()) != 1)
            {
                ERR_clear_error();
                throw TransportSecurityError("--tls-key: '" + options.tlsKey + "' does not match the certificate in '" +
                                             options.tlsCert + "'");
            }
            ssl.pem_key_cert_pairs.push_back(std::move(pair));
            if (!options.tlsClientCa.empty())
            {
                ssl.pem_root_certs = readFile("--tls-client-ca", options.tlsClientCa);
                parseCertificate("--tls-client-ca", options.tlsClientCa, ssl.pem_root_certs);
                ssl.client_certificate_request = GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY;
                transport.mode = "mtls";
            }
            else
            {
                ssl.client_certificate_request = GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE;
                transport.mode = "tls";
            }
            transport.credentials = grpc::SslServerCredentials(ssl);
        }
        else
        {
            transport.mode = "plaintext";
            const bool loopback = isLoopbackAddress(listenAddress);
            if (!loopback && !options.insecure)
            {
                throw TransportSecurityError("--listen " + listenAddress +
                                             " is not a loopback address: give --tls-cert and --tls-key, or "
                                             "--insecure to serve plaintext on it anyway");
            }
            if (!loopback)
            {
                if (transport.tokenRequired)
                {
                    throw TransportSecurityError("--token-file over plaintext needs a loopback --listen; on " +
                                                 listenAddress +
                                                 " the token would cross the network in clear, "
                                                 "so give --tls-cert and --tls-key");
                }
                transport.warnings.push_back("--insecure: serving plaintext gRPC on " + listenAddress +
                                             "; anyone who can reach it can plan and read the traffic");
                transport.credentials = grpc::InsecureServerCredentials();
            }
            else
            {
                transport.credentials =
                    transport.tokenRequired ? localCredentials(listenAddress) : grpc::InsecureServerCredentials();
            }
        }
        if (transport.tokenRequired)
        {
            transport.credentials->SetAuthMetadataProcessor(std::make_shared<BearerTokenAuthProcessor>(token));
        }
        return transport;
    }
}  // namespace gitstar::server

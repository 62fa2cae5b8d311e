#include "gitstar/client/ConnectionOptions.h"

#include <fstream>
#include <sstream>

#include <grpcpp/create_channel.h>
#include <grpcpp/security/credentials.h>

namespace gitstar
{
    namespace
    {
        std::string readFile(const std::string &what, const std::string &path)
        {
            std::ifstream in(path, std::ios::binary);
            std::ostringstream text;
            if (!in || !(text << in.rdbuf()))
            {
                throw ConnectionError(what + ": cannot read '" + path + "'");
            }
            return text.str();
        }

        std::string tokenOf(const ConnectionOptions &options)
        {
            if (!options.token.empty() || options.tokenFile.empty())
            {
                return options.token;
            }
            std::string token = readFile("token file", options.tokenFile);
            const auto end = token.find_last_not_of(" \t\r\n\f\v");
            token.erase(end == std::string::npos ? 0 : end + 1);
            if (token.empty())
            {
                throw ConnectionError("token file: '" + options.tokenFile + "' is empty");
            }
            return token;
        }

        /** Sends the bearer token with every call on a TLS channel. */
        class BearerTokenPlugin : public grpc::MetadataCredentialsPlugin
        {
        public:
            explicit BearerTokenPlugin(std::string authorization) : authorization_(std::move(authorization)) {}

            bool IsBlocking() const override { return false; }

            grpc::Status GetMetadata(grpc::string_ref, grpc::string_ref, const grpc::AuthContext &,
                                     std::multimap<grpc::string, grpc::string> *metadata) override
            {
                metadata->insert({"authorization", authorization_});
                return grpc::Status::OK;
            }

        private:
            std::string authorization_;
        };
    }  // namespace

    Connection::Connection(const std::string &address, const ConnectionOptions &options)
    {
        grpc::ChannelArguments arguments;
        // Plans stream large paths back; the server bounds what it accepts, the client accepts what it asked.
        arguments.SetMaxReceiveMessageSize(-1);
        if (!options.loadBalancingPolicy.empty())
        {
            arguments.SetLoadBalancingPolicyName(options.loadBalancingPolicy);
        }
        const std::string token = tokenOf(options);
        const std::string authorization = token.empty() ? "" : "Bearer " + token;

        std::shared_ptr<grpc::ChannelCredentials> credentials;
        if (options.tls())
        {
            if (options.tlsCert.empty() != options.tlsKey.empty())
            {
                throw ConnectionError("a client certificate needs its key and a key its certificate");
            }
            grpc::SslCredentialsOptions ssl;
            if (!options.tlsCa.empty())
            {
                ssl.pem_root_certs = readFile("TLS CA", options.tlsCa);
            }
            if (!options.tlsCert.empty())
            {
                ssl.pem_cert_chain = readFile("TLS certificate", options.tlsCert);
                ssl.pem_private_key = readFile("TLS key", options.tlsKey);
            }
            credentials = grpc::SslCredentials(ssl);
            if (!authorization.empty())
            {
                credentials = grpc::CompositeChannelCredentials(
                    credentials,
                    grpc::MetadataCredentialsFromPlugin(std::make_unique<BearerTokenPlugin>(authorization)));
            }
            if (!options.serverNameOverride.empty())
            {
                arguments.SetSslTargetNameOverride(options.serverNameOverride);
            }
        }
        else
        {
            credentials = grpc::InsecureChannelCredentials();
            perCallAuthorization_ = authorization;
        }
        channel_ = grpc::CreateCustomChannel(address, credentials, arguments);
    }

    void Connection::prepare(grpc::ClientContext &context) const
    {
        if (!perCallAuthorization_.empty())
        {
            context.AddMetadata("authorization", perCallAuthorization_);
        }
    }
}  // namespace gitstar

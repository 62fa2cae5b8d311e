#include "ConnectionFlags.h"

namespace gitstar::cli
{
    void addConnectionFlags(CLI::App &app, ConnectionOptions &options)
    {
        const std::string group = "Transport security";
        app.add_option("--tls-ca", options.tlsCa, "PEM CA bundle to verify the server with; turns TLS on")
            ->envname("GITSTAR_TLS_CA")
            ->group(group);
        app.add_option("--tls-cert", options.tlsCert, "PEM client certificate, for a server with mutual TLS")
            ->envname("GITSTAR_CLIENT_CERT")
            ->group(group);
        app.add_option("--tls-key", options.tlsKey, "PEM private key of --tls-cert")
            ->envname("GITSTAR_CLIENT_KEY")
            ->group(group);
        app.add_option("--tls-server-name", options.serverNameOverride,
                       "Name the server certificate must carry, when it differs from the --server host")
            ->envname("GITSTAR_TLS_SERVER_NAME")
            ->group(group);
        app.add_option("--token-file", options.tokenFile, "File holding the bearer token the server requires")
            ->envname("GITSTAR_TOKEN_FILE")
            ->group(group);
        // Subcommands pass options they do not know to the parent, so `gitstar health --tls-ca F` works too.
        app.fallthrough();
    }
}  // namespace gitstar::cli

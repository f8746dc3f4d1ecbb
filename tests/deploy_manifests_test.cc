// Structural checks of deploy/: the docker-compose file, the Kubernetes manifests and the
// Dockerfile agree with each other and with the binaries' flags. No Docker engine or cluster
// runs on CI machines, so these read the files; tests/study_integration_test.cc runs the same
// topology (PostgreSQL, a pool of workers balanced by round_robin, the coordinator) as
// processes.
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "tests/support/binaries.h"
#include "tests/support/child_process.h"
#include "yaml-cpp/yaml.h"

namespace sprung {
namespace {

std::string DeployPath(const std::string& name) {
  auto src = testing::SourceDir();
  EXPECT_TRUE(src.ok()) << src.status();
  return (src.ok() ? *src : ".") + "/deploy/" + name;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<YAML::Node> LoadAll(const std::string& name) {
  return YAML::LoadAll(ReadFile(DeployPath(name)));
}

// Every "FROM ... AS target" of the Dockerfile.
std::set<std::string> DockerTargets() {
  std::set<std::string> out;
  const std::string text = ReadFile(DeployPath("Dockerfile"));
  std::regex from(R"(^FROM\s+\S+\s+AS\s+(\S+))", std::regex::multiline | std::regex::icase);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), from); it != std::sregex_iterator();
       ++it) {
    out.insert((*it)[1]);
  }
  return out;
}

TEST(DeployCompose, DefinesPostgresWithAHealthCheckAndAVolumeAndTheThreeSprungServices) {
  YAML::Node compose = YAML::LoadFile(DeployPath("docker-compose.yml"));
  YAML::Node services = compose["services"];
  for (const char* s : {"postgres", "worker", "coordinator", "cli"}) {
    EXPECT_TRUE(services[s].IsDefined()) << "service " << s;
  }
  // Debian's PostgreSQL 15, built like the other images: no registry needed.
  EXPECT_EQ(services["postgres"]["build"]["target"].as<std::string>(), "postgres");
  EXPECT_TRUE(services["postgres"]["healthcheck"]["test"].IsDefined());
  EXPECT_TRUE(services["postgres"]["volumes"].IsSequence());
  EXPECT_EQ(services["coordinator"]["depends_on"]["postgres"]["condition"].as<std::string>(),
            "service_healthy");
}

TEST(DeployCompose, CoordinatorReachesEveryWorkerReplicaThroughDnsOnTheWorkersPort) {
  YAML::Node services = YAML::LoadFile(DeployPath("docker-compose.yml"))["services"];
  const std::string workers =
      services["coordinator"]["environment"]["SPRUNG_WORKERS"].as<std::string>();
  std::smatch m;
  ASSERT_TRUE(std::regex_match(workers, m, std::regex(R"(dns:///worker:(\d+))"))) << workers;
  const std::string listen = services["worker"]["command"][1].as<std::string>();
  EXPECT_EQ(listen, "0.0.0.0:" + m[1].str());
  EXPECT_FALSE(services["coordinator"]["environment"]["SPRUNG_DB"].as<std::string>().empty());
}

TEST(DeployCompose, EveryBuildTargetExistsInTheDockerfile) {
  YAML::Node services = YAML::LoadFile(DeployPath("docker-compose.yml"))["services"];
  const std::set<std::string> targets = DockerTargets();
  for (auto it = services.begin(); it != services.end(); ++it) {
    if (!it->second["build"]) continue;
    EXPECT_TRUE(targets.count(it->second["build"]["target"].as<std::string>()))
        << it->first.as<std::string>();
  }
}

// Debian 12's only Compose client is docker-compose 1.29, which refuses a top-level `name:`;
// the project name comes from deploy/.env instead, which 1.x and v2 both read from the file's
// directory (docs/operations.md).
TEST(DeployCompose, DebiansComposeClientAcceptsTheFileAndTheProjectIsNamedSprung) {
  const YAML::Node compose = LoadAll("docker-compose.yml").at(0);
  EXPECT_FALSE(compose["name"].IsDefined()) << "docker-compose 1.29 refuses a top-level name:";
  EXPECT_NE(ReadFile(DeployPath(".env")).find("\nCOMPOSE_PROJECT_NAME=sprung\n"),
            std::string::npos);
  testing::ChildProcessOptions options;
  options.binary = "/usr/bin/env";  // docker-compose from PATH (scripts/packages-test.txt)
  options.args = {"docker-compose", "-f", DeployPath("docker-compose.yml"), "config", "-q"};
  absl::StatusOr<testing::CommandResult> r = testing::RunCommand(options, absl::Minutes(2));
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->exit.code, 0) << "docker-compose config (install it: scripts/bootstrap --tests):\n"
                             << r->stderr_text;
}

TEST(Dockerfile, RuntimeImagesRunAsAnUnprivilegedUser) {
  const std::string text = ReadFile(DeployPath("Dockerfile"));
  EXPECT_NE(text.find("USER 10001"), std::string::npos);
  EXPECT_NE(text.find("scripts/packages.txt"), std::string::npos)
      << "the build stage must install what scripts/bootstrap installs";
  for (const char* t : {"build", "runtime", "worker", "coordinator", "cli", "proxy", "postgres"}) {
    EXPECT_TRUE(DockerTargets().count(t)) << t;
  }
}

// All manifests of deploy/k8s by kind and name.
std::map<std::string, YAML::Node> Manifests() {
  std::map<std::string, YAML::Node> out;
  for (const char* file : {"k8s/worker.yaml", "k8s/coordinator.yaml", "k8s/postgres.yaml"}) {
    for (const YAML::Node& doc : LoadAll(file)) {
      EXPECT_TRUE(doc["apiVersion"].IsDefined()) << file;
      EXPECT_TRUE(doc["kind"].IsDefined()) << file;
      EXPECT_TRUE(doc["metadata"]["name"].IsDefined()) << file;
      out[doc["kind"].as<std::string>() + "/" + doc["metadata"]["name"].as<std::string>()] = doc;
    }
  }
  return out;
}

TEST(DeployKubernetes, WorkersSitBehindAHeadlessServiceThatSelectsTheirPods) {
  auto m = Manifests();
  ASSERT_TRUE(m.count("Deployment/sprung-worker"));
  ASSERT_TRUE(m.count("Service/sprung-worker"));
  YAML::Node svc = m["Service/sprung-worker"];
  EXPECT_EQ(svc["spec"]["clusterIP"].as<std::string>(), "None");
  YAML::Node labels = m["Deployment/sprung-worker"]["spec"]["template"]["metadata"]["labels"];
  for (auto it = svc["spec"]["selector"].begin(); it != svc["spec"]["selector"].end(); ++it) {
    EXPECT_EQ(labels[it->first.as<std::string>()].as<std::string>(), it->second.as<std::string>());
  }
}

TEST(DeployKubernetes, TheAutoscalerScalesTheWorkerDeploymentOnCpu) {
  auto m = Manifests();
  ASSERT_TRUE(m.count("HorizontalPodAutoscaler/sprung-worker"));
  YAML::Node hpa = m["HorizontalPodAutoscaler/sprung-worker"]["spec"];
  EXPECT_EQ(hpa["scaleTargetRef"]["kind"].as<std::string>(), "Deployment");
  EXPECT_EQ(hpa["scaleTargetRef"]["name"].as<std::string>(), "sprung-worker");
  EXPECT_EQ(hpa["metrics"][0]["resource"]["name"].as<std::string>(), "cpu");
  EXPECT_LE(hpa["minReplicas"].as<int>(), hpa["maxReplicas"].as<int>());
}

TEST(DeployKubernetes, TheCoordinatorResolvesTheWorkerServiceOnItsPort) {
  auto m = Manifests();
  ASSERT_TRUE(m.count("Deployment/sprung-coordinator"));
  YAML::Node container = m["Deployment/sprung-coordinator"]["spec"]["template"]["spec"]["containers"][0];
  std::string workers;
  for (const auto& e : container["env"]) {
    if (e["name"].as<std::string>() == "SPRUNG_WORKERS") workers = e["value"].as<std::string>();
  }
  const int port = m["Service/sprung-worker"]["spec"]["ports"][0]["port"].as<int>();
  EXPECT_EQ(workers, "dns:///sprung-worker:" + std::to_string(port));
}

TEST(DeployKubernetes, EveryContainerHasResourcesProbesAndRunsAsNonRoot) {
  for (auto& [name, doc] : Manifests()) {
    const std::string kind = doc["kind"].as<std::string>();
    if (kind != "Deployment" && kind != "StatefulSet") continue;
    YAML::Node pod = doc["spec"]["template"]["spec"];
    for (const auto& c : pod["containers"]) {
      EXPECT_TRUE(c["resources"]["requests"]["cpu"].IsDefined()) << name;
      EXPECT_TRUE(c["resources"]["requests"]["memory"].IsDefined()) << name;
      EXPECT_TRUE(c["readinessProbe"].IsDefined()) << name;
      EXPECT_TRUE(c["livenessProbe"].IsDefined()) << name;
    }
    if (name.find("sprung-postgres") == std::string::npos) {
      EXPECT_TRUE(pod["securityContext"]["runAsNonRoot"].as<bool>()) << name;
    }
  }
}

// The HTTP port listens on the pod's loopback; the probes ask the TLS sidecar's port, whose
// configuration forwards to exactly that address.
TEST(DeployKubernetes, CoordinatorProbesAskTheTlsSidecarWhichForwardsToTheHttpPort) {
  auto m = Manifests();
  YAML::Node pod = m["Deployment/sprung-coordinator"]["spec"]["template"]["spec"];
  YAML::Node c = pod["containers"][0];
  std::string http_listen;
  const YAML::Node args = c["args"];
  for (std::size_t i = 0; i + 1 < args.size(); ++i) {
    if (args[i].as<std::string>() == "--http-listen") http_listen = args[i + 1].as<std::string>();
  }
  ASSERT_EQ(http_listen.rfind("127.0.0.1:", 0), 0u) << "HTTP must stay on loopback: " << http_listen;
  ASSERT_EQ(pod["containers"].size(), 2u);
  YAML::Node proxy = pod["containers"][1];
  ASSERT_EQ(proxy["ports"][0]["name"].as<std::string>(), "https");
  for (const char* probe : {"readinessProbe", "livenessProbe"}) {
    EXPECT_EQ(c[probe]["httpGet"]["port"].as<std::string>(), "https") << probe;
    EXPECT_EQ(c[probe]["httpGet"]["scheme"].as<std::string>(), "HTTPS") << probe;
  }
  EXPECT_EQ(c["readinessProbe"]["httpGet"]["path"].as<std::string>(), "/readyz");
  EXPECT_EQ(c["livenessProbe"]["httpGet"]["path"].as<std::string>(), "/healthz");
  const std::string conf =
      m["ConfigMap/sprung-coordinator-proxy"]["data"]["nginx.conf"].as<std::string>();
  EXPECT_NE(conf.find("proxy_pass http://" + http_listen + ";"), std::string::npos) << conf;
  const int https = proxy["ports"][0]["containerPort"].as<int>();
  EXPECT_NE(conf.find("listen " + std::to_string(https) + " ssl;"), std::string::npos) << conf;
  // The certificate the sidecar loads comes from the mounted TLS secret.
  std::string tls_mount;
  for (const auto& v : proxy["volumeMounts"]) {
    if (v["name"].as<std::string>() == "proxy-tls") tls_mount = v["mountPath"].as<std::string>();
  }
  ASSERT_FALSE(tls_mount.empty());
  EXPECT_NE(conf.find("ssl_certificate " + tls_mount + "/tls.crt;"), std::string::npos);
  EXPECT_NE(conf.find("ssl_certificate_key " + tls_mount + "/tls.key;"), std::string::npos);
}

// Several replicas (docs/operations.md, "Several coordinators"), replaced one at a time, with
// at most one down for a voluntary disruption; each named by its pod.
TEST(DeployKubernetes, CoordinatorsRunAsSeveralReplicasWithARollingUpdateAndADisruptionBudget) {
  auto m = Manifests();
  YAML::Node spec = m["Deployment/sprung-coordinator"]["spec"];
  EXPECT_GE(spec["replicas"].as<int>(), 2);
  EXPECT_EQ(spec["strategy"]["type"].as<std::string>(), "RollingUpdate");
  EXPECT_EQ(spec["strategy"]["rollingUpdate"]["maxUnavailable"].as<int>(), 0);
  ASSERT_TRUE(m.count("PodDisruptionBudget/sprung-coordinator"));
  YAML::Node pdb = m["PodDisruptionBudget/sprung-coordinator"]["spec"];
  EXPECT_GE(pdb["minAvailable"].as<int>(), 1);
  EXPECT_LT(pdb["minAvailable"].as<int>(), spec["replicas"].as<int>());
  YAML::Node labels = spec["template"]["metadata"]["labels"];
  for (auto it = pdb["selector"]["matchLabels"].begin(); it != pdb["selector"]["matchLabels"].end();
       ++it) {
    EXPECT_EQ(labels[it->first.as<std::string>()].as<std::string>(), it->second.as<std::string>());
  }
  YAML::Node c = spec["template"]["spec"]["containers"][0];
  std::string replica_id;
  for (std::size_t i = 0; i + 1 < c["args"].size(); ++i) {
    if (c["args"][i].as<std::string>() == "--replica-id") replica_id = c["args"][i + 1].as<std::string>();
  }
  EXPECT_EQ(replica_id, "$(POD_NAME)");
  bool pod_name = false;
  for (const auto& e : c["env"]) {
    pod_name |= e["name"].as<std::string>() == "POD_NAME" &&
                e["valueFrom"]["fieldRef"]["fieldPath"].as<std::string>() == "metadata.name";
  }
  EXPECT_TRUE(pod_name);
}

// Compose scales the coordinator: no fixed host port on it, the proxy publishes the ports and
// forwards to the coordinator's gRPC and HTTP ports by service name.
TEST(DeployCompose, TheCoordinatorScalesBehindTheTlsProxy) {
  YAML::Node services = YAML::LoadFile(DeployPath("docker-compose.yml"))["services"];
  EXPECT_FALSE(services["coordinator"]["ports"].IsDefined()) << "a host port stops --scale";
  EXPECT_FALSE(services["coordinator"]["container_name"].IsDefined());
  EXPECT_GE(services["coordinator"]["deploy"]["replicas"].as<int>(), 2);
  const YAML::Node command = services["coordinator"]["command"];
  std::string grpc, http;
  for (std::size_t i = 0; i + 1 < command.size(); ++i) {
    if (command[i].as<std::string>() == "--listen") grpc = command[i + 1].as<std::string>();
    if (command[i].as<std::string>() == "--http-listen") http = command[i + 1].as<std::string>();
  }
  const std::string conf = ReadFile(DeployPath("proxy/nginx.conf"));
  EXPECT_NE(conf.find("http://coordinator:" + http.substr(http.rfind(':') + 1) + ";"),
            std::string::npos);
  EXPECT_NE(conf.find("grpc://coordinator:" + grpc.substr(grpc.rfind(':') + 1) + ";"),
            std::string::npos);
  ASSERT_TRUE(services["proxy"]["ports"].IsSequence());
  std::set<std::string> published;
  for (const auto& p : services["proxy"]["ports"]) {
    const std::string s = p.as<std::string>();
    published.insert(s.substr(s.rfind(':') + 1));
  }
  for (const char* port : {"7443", "8443"}) {
    EXPECT_TRUE(published.count(port)) << port;
    EXPECT_NE(conf.find(std::string("listen ") + port + " ssl"), std::string::npos) << port;
  }
}

TEST(DeployKubernetes, SecretsTheCoordinatorReadsAreDefined) {
  auto m = Manifests();
  YAML::Node pod = m["Deployment/sprung-coordinator"]["spec"]["template"]["spec"];
  for (const auto& e : pod["containers"][0]["env"]) {
    if (!e["valueFrom"] || !e["valueFrom"]["secretKeyRef"]) continue;  // (POD_NAME: a fieldRef)
    const std::string secret = e["valueFrom"]["secretKeyRef"]["name"].as<std::string>();
    const std::string key = e["valueFrom"]["secretKeyRef"]["key"].as<std::string>();
    ASSERT_TRUE(m.count("Secret/" + secret)) << secret;
    EXPECT_TRUE(m["Secret/" + secret]["stringData"][key].IsDefined()) << secret << "." << key;
  }
}

}  // namespace
}  // namespace sprung

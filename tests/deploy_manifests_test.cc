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
  EXPECT_EQ(services["postgres"]["image"].as<std::string>().rfind("postgres:15", 0), 0u);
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
  for (const char* t : {"build", "runtime", "worker", "coordinator", "cli"}) {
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

TEST(DeployKubernetes, CoordinatorProbesAskTheHttpPortItListensOn) {
  auto m = Manifests();
  YAML::Node c = m["Deployment/sprung-coordinator"]["spec"]["template"]["spec"]["containers"][0];
  std::string http_listen;
  const YAML::Node args = c["args"];
  for (std::size_t i = 0; i + 1 < args.size(); ++i) {
    if (args[i].as<std::string>() == "--http-listen") http_listen = args[i + 1].as<std::string>();
  }
  ASSERT_FALSE(http_listen.empty());
  const std::string port = http_listen.substr(http_listen.rfind(':') + 1);
  std::string named_port;
  for (const auto& p : c["ports"]) {
    if (std::to_string(p["containerPort"].as<int>()) == port) named_port = p["name"].as<std::string>();
  }
  ASSERT_FALSE(named_port.empty()) << "no container port " << port;
  EXPECT_EQ(c["readinessProbe"]["httpGet"]["path"].as<std::string>(), "/readyz");
  EXPECT_EQ(c["readinessProbe"]["httpGet"]["port"].as<std::string>(), named_port);
  EXPECT_EQ(c["livenessProbe"]["httpGet"]["path"].as<std::string>(), "/healthz");
  EXPECT_EQ(c["livenessProbe"]["httpGet"]["port"].as<std::string>(), named_port);
}

TEST(DeployKubernetes, SecretsTheCoordinatorReadsAreDefined) {
  auto m = Manifests();
  YAML::Node pod = m["Deployment/sprung-coordinator"]["spec"]["template"]["spec"];
  for (const auto& e : pod["containers"][0]["env"]) {
    if (!e["valueFrom"]) continue;
    const std::string secret = e["valueFrom"]["secretKeyRef"]["name"].as<std::string>();
    const std::string key = e["valueFrom"]["secretKeyRef"]["key"].as<std::string>();
    ASSERT_TRUE(m.count("Secret/" + secret)) << secret;
    EXPECT_TRUE(m["Secret/" + secret]["stringData"][key].IsDefined()) << secret << "." << key;
  }
}

}  // namespace
}  // namespace sprung

// vpf bag: inspect (info) or repair (recover) MCAP recordings.
#include <cstdio>
#include <cstring>
#include <sstream>

#include "pipeline/cli_args.h"
#include "pipeline/command_main.h"
#include "pipeline/errors.h"
#include "pipeline/json.h"
#include "recorder/mcap/mcap_info.h"
#include "recorder/mcap/mcap_reader.h"
#include "recorder/mcap/mcap_recover.h"
#include "recorder/topic_catalog.h"

namespace {

// Episodes of a recording, from its vpf/episode channel (begin markers).
struct EpisodeLine {
  uint32_t env_id, episode;
  std::string path;
  int direction;
  uint64_t seed;
};

std::vector<EpisodeLine> recorded_episodes(const std::string& file) {
  std::vector<EpisodeLine> episodes;
  vpf::mcap::McapReader reader(file);
  vpf::mcap::ReadFilter filter;
  filter.topics = {"vpf/episode"};
  std::vector<uint8_t> cdr;
  reader.for_each_message(
      [&](const vpf::mcap::Message& m) {
        cdr.assign(m.data, m.data + m.size);
        const auto e = vpf::recorder::decode_episode(cdr);
        if (e && e->event() == vpf::msg::EPISODE_BEGIN)
          episodes.push_back({e->env_id(), e->episode(), e->path_name(), e->direction(), e->seed()});
      },
      filter);
  return episodes;
}

std::string compression_summary(const vpf::mcap::McapInfo& info) {
  std::string text;
  for (const auto& [name, count] : info.chunks_by_compression)
    text += (text.empty() ? "" : ", ") + (name.empty() ? std::string("none") : name) + " x" + std::to_string(count);
  return text.empty() ? "no chunks" : text;
}

void print_info_text(const vpf::mcap::McapInfo& info, const std::vector<EpisodeLine>& episodes) {
  std::printf("file:        %s (%.2f MB)%s\n", info.file.c_str(), info.file_size_bytes / 1e6,
              info.indexed ? "" : "  [no summary section: scanned; run 'vpf bag recover']");
  std::printf("library:     %s\n", info.library.c_str());
  std::printf("messages:    %llu over %.3f s\n", static_cast<unsigned long long>(info.message_count),
              info.duration_ns * 1e-9);
  std::printf("chunks:      %u (%s), %.2f MB compressed of %.2f MB\n", info.chunk_count,
              compression_summary(info).c_str(), info.chunk_compressed_bytes / 1e6,
              info.chunk_uncompressed_bytes / 1e6);
  std::printf("topics:\n");
  for (const auto& t : info.topics)
    std::printf("  %-24s %-26s %8llu msgs  (%s)\n", t.topic.c_str(), t.schema_name.c_str(),
                static_cast<unsigned long long>(t.message_count), t.message_encoding.c_str());
  std::printf("episodes:    %zu\n", episodes.size());
  for (const auto& e : episodes)
    std::printf("  env %u episode %u: path '%s' %s, seed %llu\n", e.env_id, e.episode, e.path.c_str(),
                e.direction < 0 ? "-x" : "+x", static_cast<unsigned long long>(e.seed));
  for (const auto& m : info.metadata) {
    std::printf("metadata '%s':\n", m.name.c_str());
    for (const auto& [key, value] : m.entries) std::printf("  %s: %s\n", key.c_str(), value.c_str());
  }
}

void print_info_json(const vpf::mcap::McapInfo& info, const std::vector<EpisodeLine>& episodes) {
  using vpf::Json;
  Json compression = Json::object();
  for (const auto& [name, count] : info.chunks_by_compression) compression[name.empty() ? "none" : name] = count;
  Json topics = Json::array();
  for (const auto& t : info.topics)
    topics.push_back({{"topic", t.topic},
                      {"type", t.schema_name},
                      {"schema_encoding", t.schema_encoding},
                      {"message_encoding", t.message_encoding},
                      {"messages", t.message_count}});
  Json episode_list = Json::array();
  for (const auto& e : episodes)
    episode_list.push_back({{"env_id", e.env_id},
                            {"episode", e.episode},
                            {"path", e.path},
                            {"direction", e.direction < 0 ? "-x" : "+x"},
                            {"seed", e.seed}});
  Json metadata = Json::object();
  for (const auto& m : info.metadata) {
    Json entries = Json::object();
    for (const auto& [key, value] : m.entries) entries[key] = value;
    metadata[m.name] = std::move(entries);
  }
  const Json doc{{"file", info.file},
                 {"size_bytes", info.file_size_bytes},
                 {"indexed", info.indexed},
                 {"messages", info.message_count},
                 {"start_ns", info.start_ns},
                 {"end_ns", info.end_ns},
                 {"duration_s", info.duration_ns * 1e-9},
                 {"chunks", info.chunk_count},
                 {"compression", std::move(compression)},
                 {"topics", std::move(topics)},
                 {"episodes", std::move(episode_list)},
                 {"metadata", std::move(metadata)}};
  std::fputs((vpf::dump_json(doc, -1, "vpf bag info --json") + "\n").c_str(), stdout);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace vpf;
  return run_command("vpf bag", [&] {
    CliArgs args("vpf bag",
                 "Inspect or repair MCAP recordings.\n"
                 "  vpf bag info RUN.mcap [--json]       topics, types, counts, duration, episodes, size, compression\n"
                 "  vpf bag recover BROKEN.mcap FIXED.mcap   a file cut short becomes a valid indexed file");
    args.allow_positionals("info|recover FILE [FIXED]", 2, 3);
    args.add_switch("json", "info: one JSON object");
    if (!args.parse(argc, argv)) return kExitOk;
    const auto& words = args.positionals();
    if (words[0] == "info") {
      if (words.size() != 2) throw UsageError("usage: vpf bag info RUN.mcap [--json]");
      const mcap::McapInfo info = mcap::info(words[1]);
      const auto episodes = recorded_episodes(words[1]);
      args.get_switch("json") ? print_info_json(info, episodes) : print_info_text(info, episodes);
      return kExitOk;
    }
    if (words[0] == "recover") {
      if (words.size() != 3) throw UsageError("usage: vpf bag recover BROKEN.mcap FIXED.mcap");
      if (words[1] == words[2]) throw UsageError("recover writes a new file: FIXED must differ from BROKEN");
      const mcap::RecoverResult r = mcap::recover(words[1], words[2]);
      std::printf("vpf bag recover: %llu messages in %llu chunks (%llu channels) kept in %s; %llu bytes dropped (%s)\n",
                  static_cast<unsigned long long>(r.messages), static_cast<unsigned long long>(r.chunks),
                  static_cast<unsigned long long>(r.channels), words[2].c_str(),
                  static_cast<unsigned long long>(r.bytes_dropped), r.stopped_because.c_str());
      return kExitOk;
    }
    throw UsageError("unknown bag command '" + words[0] + "' (info or recover)");
  });
}

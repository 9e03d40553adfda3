#include "trainer/learning/checkpoint.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <torch/serialize/input-archive.h>
#include <torch/serialize/output-archive.h>

#include "pipeline/errors.h"

namespace vpf::trainer {
namespace {

constexpr char kMagic[8] = {'V', 'P', 'F', 'C', 'K', 'P', 'T', '\n'};
constexpr size_t kHeaderBytes = sizeof kMagic + 4 + 8 + 8;

uint64_t fnv1a64(const std::string& bytes) {
  uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : bytes) hash = (hash ^ c) * 1099511628211ull;
  return hash;
}

// Every parameter's name and shape, e.g. "layers.conv1.weight[32,3,5,5];...".
std::string network_signature(torch::nn::Module& module) {
  std::string text;
  for (const auto& p : module.named_parameters()) {
    text += p.key() + "[";
    for (int64_t d = 0; d < p.value().dim(); ++d) text += (d ? "," : "") + std::to_string(p.value().size(d));
    text += "];";
  }
  return text;
}

template <class T>
void put(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

template <class T>
T get(const std::string& in, size_t offset) {
  T value;
  std::memcpy(&value, in.data() + offset, sizeof value);
  return value;
}

std::string read_payload(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("checkpoint '" + file + "': cannot open (missing or unreadable)");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw InputError("checkpoint '" + file + "': not a vpf checkpoint (bad magic)");
  const uint32_t version = get<uint32_t>(bytes, 8);
  if (version != kCheckpointVersion)
    throw InputError("checkpoint '" + file + "': format version " + std::to_string(version) + ", this build reads " +
                     std::to_string(kCheckpointVersion));
  const uint64_t length = get<uint64_t>(bytes, 12);
  if (bytes.size() - kHeaderBytes != length)
    throw InputError("checkpoint '" + file + "': truncated or padded (" + std::to_string(bytes.size() - kHeaderBytes) +
                     " payload bytes, header says " + std::to_string(length) + ")");
  std::string payload = bytes.substr(kHeaderBytes);
  if (fnv1a64(payload) != get<uint64_t>(bytes, 20))
    throw InputError("checkpoint '" + file + "': corrupt (checksum mismatch)");
  return payload;
}

void open_archive(const std::string& file, torch::serialize::InputArchive& archive) {
  std::istringstream stream(read_payload(file));
  try {
    archive.load_from(stream);
  } catch (const std::exception& e) {
    throw InputError("checkpoint '" + file + "': unreadable archive: " + std::string(e.what()).substr(0, 200));
  }
}

CheckpointInfo read_info(const std::string& file, torch::serialize::InputArchive& archive) {
  CheckpointInfo info;
  c10::IValue value;
  archive.read("epoch", value);
  info.epoch = value.toInt();
  archive.read("seed", value);
  info.seed = static_cast<uint64_t>(value.toInt());
  archive.read("config", value);
  info.config_text = value.toStringRef();
  torch::Tensor scaling;
  archive.read("scaling", scaling);
  const torch::Tensor s = scaling.to(torch::kFloat64).contiguous();
  info.scaling =
      OutputScaling::from_values(std::vector<double>(s.data_ptr<double>(), s.data_ptr<double>() + s.numel()));
  archive.read("has_critic", value);
  info.has_critic = value.toBool();
  return info;
}

void check_network(const std::string& file, torch::serialize::InputArchive& archive, const std::string& key,
                   torch::nn::Module& module) {
  c10::IValue stored;
  archive.read(key + "_network", stored);
  if (stored.toStringRef() != network_signature(module))
    throw InputError("checkpoint '" + file + "': its " + key + " is a different network (layers or shapes differ)");
}

}  // namespace

void save_checkpoint(const std::string& file, const CheckpointInfo& info, Actor& actor,
                     torch::optim::Optimizer& actor_optimizer, Critic* critic,
                     torch::optim::Optimizer* critic_optimizer) {
  torch::serialize::OutputArchive archive;
  archive.write("epoch", c10::IValue(info.epoch));
  archive.write("seed", c10::IValue(static_cast<int64_t>(info.seed)));
  archive.write("config", c10::IValue(info.config_text));
  archive.write("scaling", torch::tensor(info.scaling.to_values(), torch::kFloat64));
  archive.write("has_critic", c10::IValue(critic != nullptr));
  const auto nested = [&](const std::string& key, auto& saveable) {
    torch::serialize::OutputArchive part;
    saveable.save(part);
    archive.write(key, part);
  };
  archive.write("actor_network", c10::IValue(network_signature(*actor)));
  nested("actor", *actor);
  nested("actor_optimizer", actor_optimizer);
  if (critic) {
    archive.write("critic_network", c10::IValue(network_signature(**critic)));
    nested("critic", **critic);
    if (critic_optimizer) nested("critic_optimizer", *critic_optimizer);
  }
  std::ostringstream payload_stream;
  archive.save_to(payload_stream);
  const std::string payload = payload_stream.str();
  std::string header(kMagic, sizeof kMagic);
  put<uint32_t>(header, kCheckpointVersion);
  put<uint64_t>(header, payload.size());
  put<uint64_t>(header, fnv1a64(payload));

  const std::string tmp = file + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(header.data(), static_cast<std::streamsize>(header.size()));
    out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
    if (!out.flush()) throw InputError("checkpoint '" + file + "': cannot write " + tmp);
  }
  std::error_code error;
  std::filesystem::rename(tmp, file, error);
  if (error) throw InputError("checkpoint '" + file + "': cannot rename " + tmp + ": " + error.message());
}

CheckpointInfo read_checkpoint_info(const std::string& file) {
  torch::serialize::InputArchive archive;
  open_archive(file, archive);
  try {
    return read_info(file, archive);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError("checkpoint '" + file + "': missing or bad entry: " + std::string(e.what()).substr(0, 200));
  }
}

CheckpointInfo load_checkpoint(const std::string& file, Actor& actor, torch::optim::Optimizer* actor_optimizer,
                               Critic* critic, torch::optim::Optimizer* critic_optimizer) {
  torch::serialize::InputArchive archive;
  open_archive(file, archive);
  try {
    const CheckpointInfo info = read_info(file, archive);
    if (critic && !info.has_critic) throw InputError("checkpoint '" + file + "': holds no critic");
    const auto nested = [&](const std::string& key, auto& loadable) {
      torch::serialize::InputArchive part;
      archive.read(key, part);
      loadable.load(part);
    };
    check_network(file, archive, "actor", *actor);
    nested("actor", *actor);
    if (actor_optimizer) nested("actor_optimizer", *actor_optimizer);
    if (critic) {
      check_network(file, archive, "critic", **critic);
      nested("critic", **critic);
      if (critic_optimizer) nested("critic_optimizer", *critic_optimizer);
    }
    return info;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError("checkpoint '" + file + "': missing or bad entry: " + std::string(e.what()).substr(0, 200));
  }
}

}  // namespace vpf::trainer

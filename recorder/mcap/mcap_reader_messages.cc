// McapReader::for_each_message: chunks loaded one at a time (several only where their
// time ranges overlap) and merged into one log-time-ordered stream.
#include <algorithm>
#include <cstring>

#include "recorder/mcap/mcap_error.h"
#include "recorder/mcap/mcap_reader.h"

namespace vpf::mcap {

// The messages of one loaded unit that pass the filter, sorted by log time (stable).
struct McapReader::Cursor {
  struct Entry {
    uint64_t log_time_ns;
    size_t offset;  // of the Message record within `records`
  };
  std::unique_ptr<ByteBuffer> content;
  std::unique_ptr<ByteBuffer> decompressed;
  const uint8_t* records = nullptr;
  std::vector<Entry> entries;
  size_t next = 0;
  size_t order = 0;  // file order of the unit: breaks ties between equal log times

  uint64_t time() const { return entries[next].log_time_ns; }
};

void McapReader::load(const Unit& unit, size_t order, const std::vector<bool>& wanted, const ReadFilter& filter,
                      Cursor& cursor) {
  const std::string& file = source_.path();
  auto take_buffer = [&] {
    if (spare_buffers_.empty()) return std::make_unique<ByteBuffer>();
    auto b = std::move(spare_buffers_.back());
    spare_buffers_.pop_back();
    return b;
  };
  cursor.content = take_buffer();
  cursor.content->resize(static_cast<size_t>(unit.length));
  const uint8_t* data = cursor.content->data();
  source_.read(unit.offset, unit.length, cursor.content->data(), unit.is_chunk ? "Chunk record" : "Message record");
  size_t size = static_cast<size_t>(unit.length);
  if (unit.is_chunk) {
    if (unit.length < kRecordPrefixSize || data[0] != static_cast<uint8_t>(Op::chunk) ||
        load_le<uint64_t>(data + 1) != unit.length - kRecordPrefixSize) {
      throw McapError(file, "ChunkIndex points" + at_offset(unit.offset) + ", where there is no " + "Chunk record of " +
                                std::to_string(unit.length) + " bytes");
    }
    cursor.decompressed = take_buffer();
    DecodedChunk chunk = decoder_.decode(file, unit.offset, data + kRecordPrefixSize, unit.length - kRecordPrefixSize,
                                         *cursor.decompressed);
    data = chunk.records;
    size = chunk.size;
  }
  cursor.records = data;
  cursor.entries.clear();
  cursor.next = 0;
  cursor.order = order;

  size_t walked = walk_records(data, size, [&](uint8_t op, const uint8_t* body, uint64_t length, size_t pos) {
    if (op == static_cast<uint8_t>(Op::message)) {
      if (length < kMessagePrefixSize - kRecordPrefixSize) {
        throw McapError(file, "malformed Message record (" + std::to_string(length) + " bytes) in the Chunk record" +
                                  at_offset(unit.offset));
      }
      uint16_t channel_id = load_le<uint16_t>(body);
      uint64_t log_time_ns = load_le<uint64_t>(body + 6);
      if ((wanted.empty() || wanted[channel_id]) && log_time_ns >= filter.start_ns && log_time_ns <= filter.end_ns) {
        cursor.entries.push_back(Cursor::Entry{log_time_ns, pos});
      }
    } else if (op == static_cast<uint8_t>(Op::schema) || op == static_cast<uint8_t>(Op::channel)) {
      ByteParser in(body, static_cast<size_t>(length), file, unit.offset, op_name(op).c_str());
      if (op == static_cast<uint8_t>(Op::schema)) register_schema(parse_schema(in));
      if (op == static_cast<uint8_t>(Op::channel)) register_channel(parse_channel(in));
    }
  });
  if (walked != size) {
    throw McapError(file, "malformed Chunk record" + at_offset(unit.offset) + ": the record at byte " +
                              std::to_string(walked) + " of its records runs past their end");
  }
  auto by_time = [](const Cursor::Entry& a, const Cursor::Entry& b) { return a.log_time_ns < b.log_time_ns; };
  if (!std::is_sorted(cursor.entries.begin(), cursor.entries.end(), by_time)) {
    std::stable_sort(cursor.entries.begin(), cursor.entries.end(), by_time);
  }
}

void McapReader::for_each_message(const std::function<void(const Message&)>& on_message, const ReadFilter& filter) {
  // Which channels pass: those named by id or by topic; no names means all.
  std::vector<bool> wanted;
  if (!filter.channel_ids.empty() || !filter.topics.empty()) {
    wanted.assign(65536, false);
    for (uint16_t id : filter.channel_ids) wanted[id] = true;
    for (const auto& [id, channel] : channels_) {
      if (filter.topics.count(channel.topic) != 0) wanted[id] = true;
    }
  }
  auto may_hold_wanted = [&](const Unit& unit) {
    if (unit.end_ns < filter.start_ns || unit.start_ns > filter.end_ns) return false;
    if (wanted.empty() || !unit.is_chunk || unit.chunk->message_index_offsets.empty()) return true;
    for (const auto& [id, offset] : unit.chunk->message_index_offsets) {
      if (wanted[id]) return true;
    }
    return false;
  };

  // Units in the order they must be loaded: by start time, then file order.
  std::vector<size_t> pending;
  for (size_t i = 0; i < units_.size(); ++i) {
    if (may_hold_wanted(units_[i])) pending.push_back(i);
  }
  std::stable_sort(pending.begin(), pending.end(),
                   [&](size_t a, size_t b) { return units_[a].start_ns < units_[b].start_ns; });

  // A min-heap of loaded cursors on (next log time, file order).
  auto later = [](const Cursor* a, const Cursor* b) {
    return a->time() != b->time() ? a->time() > b->time() : a->order > b->order;
  };
  std::vector<std::unique_ptr<Cursor>> cursors;  // owns every cursor of this call
  std::vector<Cursor*> heap;
  std::vector<Cursor*> idle;
  auto release = [&](Cursor* c) {
    if (c->content) spare_buffers_.push_back(std::move(c->content));
    if (c->decompressed) spare_buffers_.push_back(std::move(c->decompressed));
    idle.push_back(c);
  };

  size_t next_unit = 0;
  for (;;) {
    // Load every unit that may hold a message earlier than (or as early as) the next one.
    if (next_unit < pending.size() && (heap.empty() || units_[pending[next_unit]].start_ns <= heap.front()->time())) {
      Cursor* c;
      if (idle.empty()) {
        cursors.push_back(std::make_unique<Cursor>());
        c = cursors.back().get();
      } else {
        c = idle.back();
        idle.pop_back();
      }
      size_t index = pending[next_unit++];
      load(units_[index], index, wanted, filter, *c);
      if (c->entries.empty()) {
        release(c);
      } else {
        heap.push_back(c);
        std::push_heap(heap.begin(), heap.end(), later);
      }
      continue;
    }
    if (heap.empty()) break;

    std::pop_heap(heap.begin(), heap.end(), later);
    Cursor* c = heap.back();
    const uint8_t* body = c->records + c->entries[c->next].offset + kRecordPrefixSize;
    uint64_t length = load_le<uint64_t>(body - 8);
    Message m;
    m.channel_id = load_le<uint16_t>(body);
    m.sequence = load_le<uint32_t>(body + 2);
    m.log_time_ns = load_le<uint64_t>(body + 6);
    m.publish_time_ns = load_le<uint64_t>(body + 14);
    m.data = body + 22;
    m.size = static_cast<size_t>(length - 22);
    on_message(m);

    if (++c->next < c->entries.size()) {
      std::push_heap(heap.begin(), heap.end(), later);
    } else {
      heap.pop_back();
      release(c);
    }
  }
}

}  // namespace vpf::mcap

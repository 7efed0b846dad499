// One factory per format; each lives in that format's own file pair.
#pragma once
#include <memory>
#include <string>

#include "io/event_stream.h"

namespace edflow::io {

std::unique_ptr<EventReader> make_aedat2_reader(const std::string& path, const ReaderOptions& opts);
std::unique_ptr<EventReader> make_aedat31_reader(const std::string& path, const ReaderOptions& opts);
std::unique_ptr<EventReader> make_aedat4_reader(const std::string& path, const ReaderOptions& opts);
std::unique_ptr<EventReader> make_rpg_text_reader(const std::string& path, const ReaderOptions& opts);
std::unique_ptr<EventReader> make_evt2_reader(const std::string& path, const ReaderOptions& opts);
std::unique_ptr<EventReader> make_evt3_reader(const std::string& path, const ReaderOptions& opts);
std::unique_ptr<EventReader> make_dat_reader(const std::string& path, const ReaderOptions& opts);
std::unique_ptr<EventReader> make_hdf5_reader(const std::string& path, const ReaderOptions& opts);
std::unique_ptr<EventReader> make_csv_reader(const std::string& path, const ReaderOptions& opts);

std::unique_ptr<EventWriter> make_aedat2_writer(const std::string& path, const StreamInfo& info);
std::unique_ptr<EventWriter> make_aedat4_writer(const std::string& path, const StreamInfo& info);
std::unique_ptr<EventWriter> make_rpg_text_writer(const std::string& path, const StreamInfo& info);
std::unique_ptr<EventWriter> make_csv_writer(const std::string& path, const StreamInfo& info);
std::unique_ptr<EventWriter> make_evt2_writer(const std::string& path, const StreamInfo& info);
std::unique_ptr<EventWriter> make_evt3_writer(const std::string& path, const StreamInfo& info);
std::unique_ptr<EventWriter> make_dat_writer(const std::string& path, const StreamInfo& info);

}  // namespace edflow::io

#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

// Small helpers every reader uses, kept in one place so that they fail alike.
namespace motiondex {

// The whole file in one read; throws InputError naming the file.
std::string readWholeFile(const std::filesystem::path &file);

// A decimal or scientific number taking the whole field ("+1.5" allowed), or nullopt.
std::optional<double> toNumber(std::string_view field);

std::string lowerCase(std::string_view text);

} // namespace motiondex

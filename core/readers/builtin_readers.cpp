#include "builtin_readers.h"

#include "delimited_text_reader.h"
#include "reader_registry.h"

namespace motiondex {

void registerBuiltinReaders(ReaderRegistry &registry)
{
    registry.add(std::make_unique<DelimitedTextReader>());
}

} // namespace motiondex

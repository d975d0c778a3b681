#include "builtin_readers.h"

#include "c3d_reader.h"
#include "delimited_text_reader.h"
#include "reader_registry.h"

namespace motiondex {

void registerBuiltinReaders(ReaderRegistry &registry)
{
    registry.add(std::make_unique<DelimitedTextReader>());
    registry.add(std::make_unique<C3dReader>());
}

} // namespace motiondex

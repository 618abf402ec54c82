#include <cctype>
#include <cstddef>

#include <deltalab/core/tp_language.h>

namespace deltalab::core::tp {

std::optional<Word> findWord(std::string_view text) {
    for (const WordInfo& w : kWords) {
        if (w.text.size() != text.size()) {
            continue;
        }
        bool same = true;
        for (std::size_t i = 0; i < text.size() && same; ++i) {
            same = std::toupper(static_cast<unsigned char>(text[i])) == w.text[i];
        }
        if (same) {
            return w.word;
        }
    }
    return std::nullopt;
}

const WordInfo& wordInfo(Word word) {
    return kWords[static_cast<std::size_t>(word)];
}

} // namespace deltalab::core::tp

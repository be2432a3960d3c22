#include "lightshop/lsp/document_store.h"

#include <algorithm>

namespace lightshop::lsp {

Document::Document(std::string uri, std::string language_id, int version, std::string text)
    : uri_(std::move(uri)),
      language_id_(std::move(language_id)),
      version_(version),
      text_(std::move(text)),
      index_(text_) {}

void Document::apply(int version, const std::vector<TextChange>& changes) {
  for (const TextChange& change : changes) {
    if (!change.range) {
      text_ = change.text;
    } else {
      uint32_t begin = index_.offset(change.range->start);
      uint32_t end = index_.offset(change.range->end);
      if (end < begin) std::swap(begin, end);
      text_.replace(begin, end - begin, change.text);
    }
    index_ = LineIndex(text_);
  }
  version_ = version;
}

Document& DocumentStore::open(std::string uri, std::string language_id, int version, std::string text) {
  auto doc = std::make_unique<Document>(uri, std::move(language_id), version, std::move(text));
  Document& ref = *doc;
  documents_[std::move(uri)] = std::move(doc);
  return ref;
}

Document* DocumentStore::change(const std::string& uri, int version, const std::vector<TextChange>& changes) {
  Document* doc = find(uri);
  if (doc) doc->apply(version, changes);
  return doc;
}

void DocumentStore::close(const std::string& uri) {
  documents_.erase(uri);
}

Document* DocumentStore::find(const std::string& uri) {
  auto it = documents_.find(uri);
  return it == documents_.end() ? nullptr : it->second.get();
}

const Document* DocumentStore::find(const std::string& uri) const {
  auto it = documents_.find(uri);
  return it == documents_.end() ? nullptr : it->second.get();
}

std::vector<const Document*> DocumentStore::all() const {
  std::vector<const Document*> out;
  for (const auto& [uri, doc] : documents_) out.push_back(doc.get());
  return out;
}

}  // namespace lightshop::lsp
